stage: diffuser-x-eval
scene: hopper-medium-replay
artifact: docs/eval-hopper-medium-replay-extendable-diffuser-x-return-15.json docs/eval-hopper-medium-replay-extendable-diffuser-x-return-full-3.json
seconds: 796
threads: 1
host_cpus: 2
git_commit: faff669
finished: 2026-12-24T10:20:29Z
return: 13.0 +- 0.6 over 15 seeds
return-full: 12.6 +- 5.2 over 3 seeds
