stage: diffuser-x-eval
scene: walker2d-medium-replay
artifact: docs/eval-walker2d-medium-replay-extendable-diffuser-x-return-15.json docs/eval-walker2d-medium-replay-extendable-diffuser-x-return-full-3.json
seconds: 1515
threads: 1
host_cpus: 2
git_commit: c627829
finished: 2026-12-24T10:50:15Z
return: 9.1 +- 1.0 over 15 seeds
return-full: 11.6 +- 0.4 over 3 seeds
