stage: hmd-x-heads
scene: walker2d-medium-expert
artifact: src/hmd_planner/models/extendable/walker2d-medium-expert/hmd-x
seconds: 0
threads: 1
host_cpus: 2
git_commit: 64953f5
finished: 2026-12-23T16:06:29Z
