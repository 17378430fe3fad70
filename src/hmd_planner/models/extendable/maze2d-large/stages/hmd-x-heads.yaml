stage: hmd-x-heads
scene: maze2d-large
artifact: src/hmd_planner/models/extendable/maze2d-large/hmd-x
seconds: 25
threads: 1
host_cpus: 2
git_commit: 78b97d6
finished: 2026-12-24T02:23:05Z
