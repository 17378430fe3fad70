stage: diffuser-heads
scene: kitchen-partial
artifact: src/hmd_planner/models/extendable/kitchen-partial/diffuser
seconds: 0
threads: 1
host_cpus: 2
git_commit: 7db1066
finished: 2026-12-22T07:44:55Z
