stage: hmd-x-eval
scene: kitchen-partial
artifact: docs/eval-kitchen-partial-extendable-hmd-x-partial-15.json
seconds: 182
threads: 1
host_cpus: 2
git_commit: 52bec26
finished: 2026-12-21T17:13:33Z
partial: 18.3 +- 3.0 over 15 seeds
