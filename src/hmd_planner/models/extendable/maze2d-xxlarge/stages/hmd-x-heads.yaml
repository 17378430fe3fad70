stage: hmd-x-heads
scene: maze2d-xxlarge
artifact: src/hmd_planner/models/extendable/maze2d-xxlarge/hmd-x
seconds: 33
threads: 1
host_cpus: 2
git_commit: 7a6e0b6
finished: 2026-12-24T06:44:19Z
