stage: hmd-x-eval
scene: walker2d-medium
artifact: docs/eval-walker2d-medium-extendable-hmd-x-return-15.json
seconds: 279
threads: 1
host_cpus: 2
git_commit: 47dd313
finished: 2026-12-22T14:37:30Z
return: 69.0 +- 6.2 over 15 seeds
