stage: diffuser-x-eval
scene: kitchen-mixed
artifact: docs/eval-kitchen-mixed-extendable-diffuser-x-mixed-15.json docs/eval-kitchen-mixed-extendable-diffuser-x-mixed-full-3.json
seconds: 1563
threads: 1
host_cpus: 2
git_commit: 049b845
finished: 2026-12-22T11:44:21Z
mixed: 5.0 +- 2.7 over 15 seeds
mixed-full: 8.3 +- 8.3 over 3 seeds
