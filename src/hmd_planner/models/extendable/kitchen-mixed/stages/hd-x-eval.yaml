stage: hd-x-eval
scene: kitchen-mixed
artifact: docs/eval-kitchen-mixed-extendable-hd-x-mixed-15.json
seconds: 111
threads: 1
host_cpus: 2
git_commit: 4b101d3
finished: 2026-12-22T10:37:10Z
mixed: 21.7 +- 4.1 over 15 seeds
