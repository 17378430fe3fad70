stage: hd-x-eval
scene: walker2d-medium-expert
artifact: docs/eval-walker2d-medium-expert-extendable-hd-x-return-15.json
seconds: 134
threads: 1
host_cpus: 2
git_commit: 9145bd8
finished: 2026-12-23T16:33:18Z
return: 15.9 +- 1.4 over 15 seeds
