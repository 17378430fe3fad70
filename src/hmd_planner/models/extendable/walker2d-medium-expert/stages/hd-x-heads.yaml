stage: hd-x-heads
scene: walker2d-medium-expert
artifact: src/hmd_planner/models/extendable/walker2d-medium-expert/hd-x
seconds: 59
threads: 1
host_cpus: 2
git_commit: 584145a
finished: 2026-12-23T16:31:03Z
