stage: hd-x-eval
scene: walker2d-medium
artifact: docs/eval-walker2d-medium-extendable-hd-x-return-15.json
seconds: 289
threads: 1
host_cpus: 2
git_commit: dffffea
finished: 2026-12-21T00:19:54Z
return: 10.2 +- 0.1 over 15 seeds
