stage: diffuser-heads
scene: maze2d-xxlarge
artifact: src/hmd_planner/models/extendable/maze2d-xxlarge/diffuser
seconds: 0
threads: 1
host_cpus: 2
git_commit: e0dda6f
finished: 2026-12-24T13:02:37Z
