stage: pte-heads
scene: kitchen-partial
artifact: src/hmd_pte/models/kitchen-partial-segments-pte
seconds: 70
threads: 1
host_cpus: 2
git_commit: acad45e
finished: 2026-12-18T01:03:56Z
