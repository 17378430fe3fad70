stage: diffuser-eval
scene: hopper-medium
artifact: docs/eval-hopper-medium-extendable-diffuser-return-15.json docs/eval-hopper-medium-extendable-diffuser-return-full-3.json
seconds: 990
threads: 1
host_cpus: 2
git_commit: fa8ddb8
finished: 2026-12-18T00:29:11Z
return: 24.2 +- 0.7 over 15 seeds
return-full: 26.7 +- 2.7 over 3 seeds
