stage: pte-heads
scene: hopper-medium-replay
artifact: src/hmd_pte/models/hopper-medium-replay-segments-pte
seconds: 111
threads: 1
host_cpus: 2
git_commit: 255fd07
finished: 2026-12-23T21:46:28Z
