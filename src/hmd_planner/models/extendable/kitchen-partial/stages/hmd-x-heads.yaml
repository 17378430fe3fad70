stage: hmd-x-heads
scene: kitchen-partial
artifact: src/hmd_planner/models/extendable/kitchen-partial/hmd-x
seconds: 42
threads: 1
host_cpus: 2
git_commit: 057d716
finished: 2026-12-18T17:46:29Z
