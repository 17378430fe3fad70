stage: hd-x-eval
scene: hopper-medium-replay
artifact: docs/eval-hopper-medium-replay-extendable-hd-x-return-15.json
seconds: 45
threads: 1
host_cpus: 2
git_commit: 261356e
finished: 2026-12-24T07:40:52Z
return: 10.7 +- 0.1 over 15 seeds
