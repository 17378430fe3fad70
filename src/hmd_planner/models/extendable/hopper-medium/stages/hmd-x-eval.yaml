stage: hmd-x-eval
scene: hopper-medium
artifact: docs/eval-hopper-medium-extendable-hmd-x-return-15.json
seconds: 550
threads: 1
host_cpus: 2
git_commit: 8eb04a8
finished: 2026-12-17T21:29:28Z
return: 11.7 +- 0.8 over 15 seeds
