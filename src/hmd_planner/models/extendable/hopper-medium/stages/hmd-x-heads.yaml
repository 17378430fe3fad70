stage: hmd-x-heads
scene: hopper-medium
artifact: src/hmd_planner/models/extendable/hopper-medium/hmd-x
seconds: 3
threads: 1
host_cpus: 2
git_commit: 4b6a28e
finished: 2026-12-18T01:14:49Z
