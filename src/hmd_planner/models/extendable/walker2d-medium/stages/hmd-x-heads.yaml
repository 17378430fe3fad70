stage: hmd-x-heads
scene: walker2d-medium
artifact: src/hmd_planner/models/extendable/walker2d-medium/hmd-x
seconds: 86
threads: 1
host_cpus: 2
git_commit: a97bfbf
finished: 2026-12-20T20:24:18Z
