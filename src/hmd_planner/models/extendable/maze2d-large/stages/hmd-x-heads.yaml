stage: hmd-x-heads
scene: maze2d-large
artifact: src/hmd_planner/models/extendable/maze2d-large/hmd-x
seconds: 66
threads: 1
host_cpus: 2
git_commit: fdf3737
finished: 2026-12-17T11:54:31Z
