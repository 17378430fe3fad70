stage: pte-heads
scene: maze2d-giant
artifact: src/hmd_pte/models/maze2d-giant-pte/inverse_dynamics
seconds: 8
threads: 1
host_cpus: 2
git_commit: 059501a
finished: 2026-12-24T14:22:20Z
