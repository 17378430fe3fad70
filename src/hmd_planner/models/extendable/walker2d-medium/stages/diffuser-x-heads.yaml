stage: diffuser-x-heads
scene: walker2d-medium
artifact: src/hmd_planner/models/extendable/walker2d-medium/diffuser-x
seconds: 0
threads: 1
host_cpus: 2
git_commit: 930ce11
finished: 2026-12-21T13:37:46Z
