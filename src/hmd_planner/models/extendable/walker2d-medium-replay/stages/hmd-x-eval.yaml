stage: hmd-x-eval
scene: walker2d-medium-replay
artifact: docs/eval-walker2d-medium-replay-extendable-hmd-x-return-15.json
seconds: 111
threads: 1
host_cpus: 2
git_commit: 4dc67ba
finished: 2026-12-24T02:14:55Z
return: 12.5 +- 0.4 over 15 seeds
