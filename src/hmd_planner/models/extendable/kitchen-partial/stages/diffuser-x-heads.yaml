stage: diffuser-x-heads
scene: kitchen-partial
artifact: src/hmd_planner/models/extendable/kitchen-partial/diffuser-x
seconds: 0
threads: 1
host_cpus: 2
git_commit: c368482
finished: 2026-12-22T08:37:52Z
