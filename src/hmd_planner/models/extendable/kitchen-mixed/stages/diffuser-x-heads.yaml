stage: diffuser-x-heads
scene: kitchen-mixed
artifact: src/hmd_planner/models/extendable/kitchen-mixed/diffuser-x
seconds: 0
threads: 1
host_cpus: 2
git_commit: 15e1b85
finished: 2026-12-22T11:18:18Z
