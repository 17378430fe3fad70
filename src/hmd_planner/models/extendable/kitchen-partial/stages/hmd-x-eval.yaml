stage: hmd-x-eval
scene: kitchen-partial
artifact: docs/eval-kitchen-partial-extendable-hmd-x-partial-15.json
seconds: 222
threads: 1
host_cpus: 2
git_commit: 1a77b0f
finished: 2026-12-18T17:50:11Z
partial: 1.7 +- 1.7 over 15 seeds
