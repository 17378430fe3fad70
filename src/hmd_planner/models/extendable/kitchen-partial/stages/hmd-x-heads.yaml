stage: hmd-x-heads
scene: kitchen-partial
artifact: src/hmd_planner/models/extendable/kitchen-partial/hmd-x
seconds: 55
threads: 1
host_cpus: 2
git_commit: 041e2d9
finished: 2026-12-21T17:10:31Z
