stage: hmd-x-eval
scene: walker2d-medium-expert
artifact: docs/eval-walker2d-medium-expert-extendable-hmd-x-return-15.json
seconds: 476
threads: 1
host_cpus: 2
git_commit: c24812e
finished: 2026-12-23T16:14:26Z
return: 81.0 +- 7.5 over 15 seeds
