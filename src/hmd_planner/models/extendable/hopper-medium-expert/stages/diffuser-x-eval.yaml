stage: diffuser-x-eval
scene: hopper-medium-expert
artifact: docs/eval-hopper-medium-expert-extendable-diffuser-x-return-15.json docs/eval-hopper-medium-expert-extendable-diffuser-x-return-full-3.json
seconds: 1623
threads: 1
host_cpus: 2
git_commit: 84e9997
finished: 2026-12-22T07:26:01Z
return: 25.8 +- 0.7 over 15 seeds
return-full: 26.4 +- 1.2 over 3 seeds
