stage: diffuser-x-heads
scene: maze2d-xxlarge
artifact: src/hmd_planner/models/extendable/maze2d-xxlarge/diffuser-x
seconds: 0
threads: 1
host_cpus: 2
git_commit: 6915a5c
finished: 2026-12-24T14:52:34Z
