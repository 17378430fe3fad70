stage: hd-x-eval
scene: hopper-medium-expert
artifact: docs/eval-hopper-medium-expert-extendable-hd-x-return-15.json
seconds: 125
threads: 1
host_cpus: 2
git_commit: 6fb4fc9
finished: 2026-12-21T16:37:49Z
return: 23.5 +- 1.7 over 15 seeds
