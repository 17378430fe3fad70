stage: hd-x-heads
scene: hopper-medium
artifact: src/hmd_planner/models/extendable/hopper-medium/hd-x
seconds: 126
threads: 1
host_cpus: 2
git_commit: 838d197
finished: 2026-12-18T17:11:51Z
