stage: diffuser-eval
scene: hopper-medium-expert
artifact: docs/eval-hopper-medium-expert-extendable-diffuser-return-15.json docs/eval-hopper-medium-expert-extendable-diffuser-return-full-3.json
seconds: 2317
threads: 1
host_cpus: 2
git_commit: 5b0e7af
finished: 2026-12-21T22:23:17Z
return: 56.8 +- 8.4 over 15 seeds
return-full: 57.5 +- 22.9 over 3 seeds
