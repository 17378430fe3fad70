stage: hmd-x-eval
scene: hopper-medium-replay
artifact: docs/eval-hopper-medium-replay-extendable-hmd-x-return-15.json
seconds: 71
threads: 1
host_cpus: 2
git_commit: 8e3ee88
finished: 2026-12-23T22:55:59Z
return: 10.3 +- 0.6 over 15 seeds
