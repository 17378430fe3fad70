stage: hmd-x-heads
scene: maze2d-giant
artifact: src/hmd_planner/models/extendable/maze2d-giant/hmd-x
seconds: 16
threads: 1
host_cpus: 2
git_commit: d7484a0
finished: 2026-12-24T17:47:05Z
