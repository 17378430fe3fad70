stage: hmd-x-heads
scene: hopper-medium
artifact: src/hmd_planner/models/extendable/hopper-medium/hmd-x
seconds: 0
threads: 1
host_cpus: 2
git_commit: 02d7e03
finished: 2026-12-22T15:04:38Z
