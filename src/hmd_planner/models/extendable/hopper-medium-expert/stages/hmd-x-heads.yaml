stage: hmd-x-heads
scene: hopper-medium-expert
artifact: src/hmd_planner/models/extendable/hopper-medium-expert/hmd-x
seconds: 45
threads: 1
host_cpus: 2
git_commit: 98fa389
finished: 2026-12-21T14:02:39Z
