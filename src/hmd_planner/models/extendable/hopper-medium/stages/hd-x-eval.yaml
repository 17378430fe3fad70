stage: hd-x-eval
scene: hopper-medium
artifact: docs/eval-hopper-medium-extendable-hd-x-return-15.json
seconds: 394
threads: 1
host_cpus: 2
git_commit: 30244fe
finished: 2026-12-18T17:18:26Z
return: 15.5 +- 0.4 over 15 seeds
