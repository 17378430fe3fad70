stage: hd-x-heads
scene: walker2d-medium
artifact: src/hmd_planner/models/extendable/walker2d-medium/hd-x
seconds: 49
threads: 1
host_cpus: 2
git_commit: b0bc0f1
finished: 2026-12-21T00:15:04Z
