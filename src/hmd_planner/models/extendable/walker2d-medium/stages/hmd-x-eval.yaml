stage: hmd-x-eval
scene: walker2d-medium
artifact: docs/eval-walker2d-medium-extendable-hmd-x-return-15.json
seconds: 448
threads: 1
host_cpus: 2
git_commit: 4acc62d
finished: 2026-12-20T20:31:46Z
return: 10.6 +- 0.0 over 15 seeds
