stage: diffuser-x-heads
scene: walker2d-medium
artifact: src/hmd_planner/models/extendable/walker2d-medium/diffuser-x
seconds: 1
threads: 1
host_cpus: 2
git_commit: f9a8499
finished: 2026-12-21T01:56:42Z
