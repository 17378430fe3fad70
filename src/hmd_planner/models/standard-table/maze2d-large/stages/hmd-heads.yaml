stage: hmd-heads
scene: maze2d-large-standard
artifact: src/hmd_planner/models/standard-table/maze2d-large/hmd
seconds: 17
threads: 1
host_cpus: 2
git_commit: 40d8aca
finished: 2026-12-24T01:25:05Z
