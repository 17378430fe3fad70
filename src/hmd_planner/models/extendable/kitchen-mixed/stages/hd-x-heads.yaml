stage: hd-x-heads
scene: kitchen-mixed
artifact: src/hmd_planner/models/extendable/kitchen-mixed/hd-x
seconds: 40
threads: 1
host_cpus: 2
git_commit: 82f9da1
finished: 2026-12-22T10:35:18Z
