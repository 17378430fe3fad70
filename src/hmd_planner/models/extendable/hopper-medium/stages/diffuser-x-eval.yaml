stage: diffuser-x-eval
scene: hopper-medium
artifact: docs/eval-hopper-medium-extendable-diffuser-x-return-15.json docs/eval-hopper-medium-extendable-diffuser-x-return-full-3.json
seconds: 843
threads: 2
host_cpus: 2
git_commit: 88be6a0
finished: 2026-12-18T18:14:49Z
return: 24.2 +- 1.5 over 15 seeds
return-full: 26.8 +- 4.2 over 3 seeds
