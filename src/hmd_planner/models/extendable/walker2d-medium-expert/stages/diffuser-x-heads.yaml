stage: diffuser-x-heads
scene: walker2d-medium-expert
artifact: src/hmd_planner/models/extendable/walker2d-medium-expert/diffuser-x
seconds: 0
threads: 1
host_cpus: 2
git_commit: 325340d
finished: 2026-12-23T16:46:18Z
