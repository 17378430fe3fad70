stage: hmd-x-heads
scene: walker2d-medium
artifact: src/hmd_planner/models/extendable/walker2d-medium/hmd-x
seconds: 54
threads: 1
host_cpus: 2
git_commit: 4eae7bd
finished: 2026-12-21T07:28:43Z
