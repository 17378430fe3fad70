stage: pte-heads
scene: walker2d-medium
artifact: src/hmd_pte/models/walker2d-medium-segments-pte
seconds: 87
threads: 1
host_cpus: 2
git_commit: 49cb3b8
finished: 2026-12-18T19:02:50Z
