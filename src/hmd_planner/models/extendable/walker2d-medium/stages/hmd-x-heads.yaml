stage: hmd-x-heads
scene: walker2d-medium
artifact: src/hmd_planner/models/extendable/walker2d-medium/hmd-x
seconds: 0
threads: 1
host_cpus: 2
git_commit: 297591a
finished: 2026-12-22T14:32:51Z
