stage: hd-x-heads
scene: walker2d-medium
artifact: src/hmd_planner/models/extendable/walker2d-medium/hd-x
seconds: 51
threads: 1
host_cpus: 2
git_commit: 6833b99
finished: 2026-12-21T10:43:57Z
