stage: hmd-x-eval
scene: hopper-medium-expert
artifact: docs/eval-hopper-medium-expert-extendable-hmd-x-return-15.json
seconds: 218
threads: 1
host_cpus: 2
git_commit: 694783f
finished: 2026-12-22T14:16:12Z
return: 69.1 +- 8.7 over 15 seeds
