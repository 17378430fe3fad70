stage: diffuser-x-heads
scene: maze2d-giant
artifact: src/hmd_planner/models/extendable/maze2d-giant/diffuser-x
seconds: 0
threads: 1
host_cpus: 2
git_commit: fbee587
finished: 2026-12-24T20:41:27Z
