stage: hmd-x-eval
scene: hopper-medium
artifact: docs/eval-hopper-medium-extendable-hmd-x-return-15.json
seconds: 93
threads: 1
host_cpus: 2
git_commit: 0ff334e
finished: 2026-12-22T15:06:11Z
return: 28.4 +- 0.5 over 15 seeds
