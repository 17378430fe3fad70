stage: diffuser-heads
scene: walker2d-medium
artifact: src/hmd_planner/models/extendable/walker2d-medium/diffuser
seconds: 0
threads: 1
host_cpus: 2
git_commit: ef001dc
finished: 2026-12-20T20:44:03Z
