stage: hmd-x-heads
scene: hopper-medium-expert
artifact: src/hmd_planner/models/extendable/hopper-medium-expert/hmd-x
seconds: 0
threads: 1
host_cpus: 2
git_commit: 8b1300a
finished: 2026-12-22T14:12:34Z
