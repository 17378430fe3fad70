stage: hd-x-heads
scene: kitchen-partial
artifact: src/hmd_planner/models/extendable/kitchen-partial/hd-x
seconds: 39
threads: 1
host_cpus: 2
git_commit: 8948afa
finished: 2026-12-22T08:03:50Z
