stage: diffuser-heads
scene: maze2d-large
artifact: src/hmd_planner/models/extendable/maze2d-large/diffuser
seconds: 0
threads: 1
host_cpus: 2
git_commit: 304de80
finished: 2026-12-21T10:12:30Z
