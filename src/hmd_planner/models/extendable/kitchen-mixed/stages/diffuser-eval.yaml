stage: diffuser-eval
scene: kitchen-mixed
artifact: docs/eval-kitchen-mixed-extendable-diffuser-mixed-15.json docs/eval-kitchen-mixed-extendable-diffuser-mixed-full-3.json
seconds: 560
threads: 1
host_cpus: 2
git_commit: ada94ab
finished: 2026-12-22T10:40:39Z
mixed: 0.0 +- 0.0 over 15 seeds
mixed-full: 0.0 +- 0.0 over 3 seeds
