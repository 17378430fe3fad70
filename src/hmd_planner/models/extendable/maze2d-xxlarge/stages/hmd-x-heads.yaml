stage: hmd-x-heads
scene: maze2d-xxlarge
artifact: src/hmd_planner/models/extendable/maze2d-xxlarge/hmd-x
seconds: 22
threads: 1
host_cpus: 2
git_commit: e800fdb
finished: 2026-12-24T09:36:39Z
