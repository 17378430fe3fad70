stage: hmd-x-heads
scene: kitchen-mixed
artifact: src/hmd_planner/models/extendable/kitchen-mixed/hmd-x
seconds: 47
threads: 1
host_cpus: 2
git_commit: 27dd976
finished: 2026-12-22T08:54:57Z
