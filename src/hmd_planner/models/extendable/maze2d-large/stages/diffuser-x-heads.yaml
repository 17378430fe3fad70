stage: diffuser-x-heads
scene: maze2d-large
artifact: src/hmd_planner/models/extendable/maze2d-large/diffuser-x
seconds: 0
threads: 1
host_cpus: 2
git_commit: bd2dbdc
finished: 2026-12-24T00:44:31Z
