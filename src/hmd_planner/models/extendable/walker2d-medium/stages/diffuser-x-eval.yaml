stage: diffuser-x-eval
scene: walker2d-medium
artifact: docs/eval-walker2d-medium-extendable-diffuser-x-return-15.json docs/eval-walker2d-medium-extendable-diffuser-x-return-full-3.json
seconds: 4691
threads: 1
host_cpus: 2
git_commit: e3517f0
finished: 2026-12-21T03:14:53Z
return: 6.2 +- 1.1 over 15 seeds
return-full: 5.2 +- 2.8 over 3 seeds
