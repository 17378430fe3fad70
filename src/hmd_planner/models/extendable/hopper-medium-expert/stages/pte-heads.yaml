stage: pte-heads
scene: hopper-medium-expert
artifact: src/hmd_pte/models/hopper-medium-expert-segments-pte
seconds: 244
threads: 1
host_cpus: 2
git_commit: fd302e1
finished: 2026-12-21T02:40:16Z
