stage: diffuser-heads
scene: kitchen-mixed
artifact: src/hmd_planner/models/extendable/kitchen-mixed/diffuser
seconds: 1
threads: 1
host_cpus: 2
git_commit: 85bc690
finished: 2026-12-22T10:31:19Z
