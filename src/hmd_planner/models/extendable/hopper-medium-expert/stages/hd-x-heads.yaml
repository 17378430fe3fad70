stage: hd-x-heads
scene: hopper-medium-expert
artifact: src/hmd_planner/models/extendable/hopper-medium-expert/hd-x
seconds: 57
threads: 1
host_cpus: 2
git_commit: 6550b51
finished: 2026-12-21T16:35:44Z
