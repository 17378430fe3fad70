stage: diffuser-x-eval
scene: kitchen-partial
artifact: docs/eval-kitchen-partial-extendable-diffuser-x-partial-15.json docs/eval-kitchen-partial-extendable-diffuser-x-partial-full-3.json
seconds: 1555
threads: 1
host_cpus: 2
git_commit: 514edf5
finished: 2026-12-22T09:03:47Z
partial: 0.0 +- 0.0 over 15 seeds
partial-full: 0.0 +- 0.0 over 3 seeds
