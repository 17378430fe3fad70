stage: hd-x-eval
scene: kitchen-partial
artifact: docs/eval-kitchen-partial-extendable-hd-x-partial-15.json
seconds: 107
threads: 1
host_cpus: 2
git_commit: cdaa205
finished: 2026-12-22T08:05:37Z
partial: 25.0 +- 0.0 over 15 seeds
