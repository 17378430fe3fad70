stage: hmd-x-eval
scene: hopper-medium-expert
artifact: docs/eval-hopper-medium-expert-extendable-hmd-x-return-15.json
seconds: 172
threads: 1
host_cpus: 2
git_commit: df95c64
finished: 2026-12-21T14:05:31Z
return: 29.8 +- 0.5 over 15 seeds
