stage: diffuser-x-eval
scene: walker2d-medium
artifact: docs/eval-walker2d-medium-extendable-diffuser-x-return-15.json docs/eval-walker2d-medium-extendable-diffuser-x-return-full-3.json
seconds: 4077
threads: 1
host_cpus: 2
git_commit: 3020ae7
finished: 2026-12-21T22:52:37Z
return: 14.0 +- 0.3 over 15 seeds
return-full: 27.1 +- 12.0 over 3 seeds
