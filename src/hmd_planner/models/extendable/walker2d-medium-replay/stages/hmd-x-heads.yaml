stage: hmd-x-heads
scene: walker2d-medium-replay
artifact: src/hmd_planner/models/extendable/walker2d-medium-replay/hmd-x
seconds: 0
threads: 1
host_cpus: 2
git_commit: d6c750c
finished: 2026-12-24T02:13:03Z
