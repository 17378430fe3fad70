stage: hd-x-eval
scene: walker2d-medium-replay
artifact: docs/eval-walker2d-medium-replay-extendable-hd-x-return-15.json
seconds: 80
threads: 1
host_cpus: 2
git_commit: dab5f86
finished: 2026-12-24T08:31:38Z
return: 11.0 +- 0.7 over 15 seeds
