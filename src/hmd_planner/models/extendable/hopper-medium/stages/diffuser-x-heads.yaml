stage: diffuser-x-heads
scene: hopper-medium
artifact: src/hmd_planner/models/extendable/hopper-medium/diffuser-x
seconds: 1
threads: 1
host_cpus: 2
git_commit: 18d4fe1
finished: 2026-12-18T18:00:29Z
