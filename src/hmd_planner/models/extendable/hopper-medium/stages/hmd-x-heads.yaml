stage: hmd-x-heads
scene: hopper-medium
artifact: src/hmd_planner/models/extendable/hopper-medium/hmd-x
seconds: 149
threads: 1
host_cpus: 2
git_commit: acf85e0
finished: 2026-12-17T21:20:18Z
