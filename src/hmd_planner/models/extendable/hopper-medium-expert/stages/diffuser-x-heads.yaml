stage: diffuser-x-heads
scene: hopper-medium-expert
artifact: src/hmd_planner/models/extendable/hopper-medium-expert/diffuser-x
seconds: 0
threads: 1
host_cpus: 2
git_commit: 3e5108d
finished: 2026-12-22T00:28:23Z
