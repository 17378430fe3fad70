stage: hmd-x-heads
scene: hopper-medium-replay
artifact: src/hmd_planner/models/extendable/hopper-medium-replay/hmd-x
seconds: 0
threads: 1
host_cpus: 2
git_commit: 6f463af
finished: 2026-12-23T22:54:48Z
