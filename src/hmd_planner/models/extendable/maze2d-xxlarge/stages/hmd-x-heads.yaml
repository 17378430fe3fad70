stage: hmd-x-heads
scene: maze2d-xxlarge
artifact: src/hmd_planner/models/extendable/maze2d-xxlarge/hmd-x
seconds: 19
threads: 1
host_cpus: 2
git_commit: b721ed4
finished: 2026-12-22T13:21:47Z
