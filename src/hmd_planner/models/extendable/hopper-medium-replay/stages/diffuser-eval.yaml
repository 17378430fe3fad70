stage: diffuser-eval
scene: hopper-medium-replay
artifact: docs/eval-hopper-medium-replay-extendable-diffuser-return-15.json docs/eval-hopper-medium-replay-extendable-diffuser-return-full-3.json
seconds: 116
threads: 1
host_cpus: 2
git_commit: b7405ac
finished: 2026-12-24T06:58:09Z
return: 7.3 +- 0.9 over 15 seeds
return-full: 5.1 +- 2.8 over 3 seeds
