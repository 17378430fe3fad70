stage: hd-x-heads
scene: maze2d-xxlarge
artifact: src/hmd_planner/models/extendable/maze2d-xxlarge/hd-x
seconds: 13
threads: 1
host_cpus: 2
git_commit: 4f9beb6
finished: 2026-12-24T11:39:59Z
