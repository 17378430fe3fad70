stage: hmd-x-eval
scene: walker2d-medium
artifact: docs/eval-walker2d-medium-extendable-hmd-x-return-15.json
seconds: 275
threads: 1
host_cpus: 2
git_commit: 36fc65d
finished: 2026-12-21T07:33:18Z
return: 19.1 +- 2.1 over 15 seeds
