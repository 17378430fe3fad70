stage: hmd-heads
scene: maze2d-large-standard
artifact: src/hmd_planner/models/standard-table/maze2d-large/hmd
seconds: 16
threads: 1
host_cpus: 2
git_commit: 76af7e3
finished: 2026-12-23T19:31:09Z
