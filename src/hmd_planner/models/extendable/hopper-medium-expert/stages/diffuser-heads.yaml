stage: diffuser-heads
scene: hopper-medium-expert
artifact: src/hmd_planner/models/extendable/hopper-medium-expert/diffuser
seconds: 0
threads: 1
host_cpus: 2
git_commit: a015174
finished: 2026-12-21T21:12:01Z
