stage: hd-x-heads
scene: maze2d-large
artifact: src/hmd_planner/models/extendable/maze2d-large/hd-x
seconds: 16
threads: 1
host_cpus: 2
git_commit: ea35d58
finished: 2026-12-17T13:00:04Z
