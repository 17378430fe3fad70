stage: diffuser-eval
scene: walker2d-medium
artifact: docs/eval-walker2d-medium-extendable-diffuser-return-15.json docs/eval-walker2d-medium-extendable-diffuser-return-full-3.json
seconds: 5801
threads: 1
host_cpus: 2
git_commit: 370d984
finished: 2026-12-21T03:04:22Z
return: 41.2 +- 6.1 over 15 seeds
return-full: 61.4 +- 20.8 over 3 seeds
