stage: diffuser-eval
scene: kitchen-partial
artifact: docs/eval-kitchen-partial-extendable-diffuser-partial-15.json docs/eval-kitchen-partial-extendable-diffuser-partial-full-3.json
seconds: 475
threads: 1
host_cpus: 2
git_commit: 22da0be
finished: 2026-12-22T07:52:50Z
partial: 1.7 +- 1.7 over 15 seeds
partial-full: 0.0 +- 0.0 over 3 seeds
