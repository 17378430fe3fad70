stage: hd-heads
scene: maze2d-large-standard
artifact: src/hmd_planner/models/standard-table/maze2d-large/hd
seconds: 1
threads: 1
host_cpus: 2
git_commit: 7e60c81
finished: 2026-12-24T00:34:52Z
