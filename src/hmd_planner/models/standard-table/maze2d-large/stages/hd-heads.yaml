stage: hd-heads
scene: maze2d-large-standard
artifact: src/hmd_planner/models/standard-table/maze2d-large/hd
seconds: 12
threads: 1
host_cpus: 2
git_commit: 07612bb
finished: 2026-12-23T22:49:44Z
