stage: hmd-x-eval
scene: hopper-medium
artifact: docs/eval-hopper-medium-extendable-hmd-x-return-15.json
seconds: 356
threads: 1
host_cpus: 2
git_commit: 8354214
finished: 2026-12-18T01:20:45Z
return: 26.7 +- 0.6 over 15 seeds
