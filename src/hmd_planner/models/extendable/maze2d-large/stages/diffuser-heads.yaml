stage: diffuser-heads
scene: maze2d-large
artifact: src/hmd_planner/models/extendable/maze2d-large/diffuser
seconds: 0
threads: 1
host_cpus: 2
git_commit: 7c0e4fa
finished: 2026-12-24T00:43:06Z
