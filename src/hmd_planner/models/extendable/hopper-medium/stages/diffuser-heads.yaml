stage: diffuser-heads
scene: hopper-medium
artifact: src/hmd_planner/models/extendable/hopper-medium/diffuser
seconds: 0
threads: 1
host_cpus: 2
git_commit: ec81414
finished: 2026-12-17T23:19:12Z
