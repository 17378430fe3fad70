stage: diffuser-heads
scene: maze2d-large-standard
artifact: src/hmd_planner/models/standard-table/maze2d-large/diffuser
seconds: 0
threads: 1
host_cpus: 2
git_commit: 1e80a84
finished: 2026-12-24T00:30:35Z
