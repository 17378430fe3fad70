stage: hd-x-heads
scene: maze2d-large
artifact: src/hmd_planner/models/extendable/maze2d-large/hd-x
seconds: 10
threads: 1
host_cpus: 2
git_commit: d318104
finished: 2026-12-24T00:49:02Z
