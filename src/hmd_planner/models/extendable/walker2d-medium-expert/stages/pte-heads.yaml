stage: pte-heads
scene: walker2d-medium-expert
artifact: src/hmd_pte/models/walker2d-medium-expert-segments-pte
seconds: 74
threads: 1
host_cpus: 2
git_commit: 1410f2a
finished: 2026-12-22T13:40:29Z
