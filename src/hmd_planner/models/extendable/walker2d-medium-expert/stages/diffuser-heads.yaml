stage: diffuser-heads
scene: walker2d-medium-expert
artifact: src/hmd_planner/models/extendable/walker2d-medium-expert/diffuser
seconds: 0
threads: 1
host_cpus: 2
git_commit: 246cb71
finished: 2026-12-23T15:22:10Z
