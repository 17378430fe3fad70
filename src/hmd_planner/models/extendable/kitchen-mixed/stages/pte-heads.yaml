stage: pte-heads
scene: kitchen-mixed
artifact: src/hmd_pte/models/kitchen-mixed-segments-pte
seconds: 37
threads: 1
host_cpus: 2
git_commit: ce68890
finished: 2026-12-22T08:14:38Z
