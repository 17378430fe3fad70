stage: hmd-x-eval
scene: kitchen-mixed
artifact: docs/eval-kitchen-mixed-extendable-hmd-x-mixed-15.json
seconds: 122
threads: 1
host_cpus: 2
git_commit: 02c9ca5
finished: 2026-12-22T08:56:59Z
mixed: 25.0 +- 4.9 over 15 seeds
