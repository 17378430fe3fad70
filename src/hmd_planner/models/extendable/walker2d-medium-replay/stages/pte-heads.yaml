stage: pte-heads
scene: walker2d-medium-replay
artifact: src/hmd_pte/models/walker2d-medium-replay-segments-pte
seconds: 91
threads: 1
host_cpus: 2
git_commit: 2160040
finished: 2026-12-24T00:58:13Z
