stage: diffuser-heads
scene: maze2d-giant
artifact: src/hmd_planner/models/extendable/maze2d-giant/diffuser
seconds: 0
threads: 1
host_cpus: 2
git_commit: 6d6b347
finished: 2026-12-24T20:29:45Z
