stage: hd-x-heads
scene: maze2d-giant
artifact: src/hmd_planner/models/extendable/maze2d-giant/hd-x
seconds: 10
threads: 1
host_cpus: 2
git_commit: d153944
finished: 2026-12-24T18:07:12Z
