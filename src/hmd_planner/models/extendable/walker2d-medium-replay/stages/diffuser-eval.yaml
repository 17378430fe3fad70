stage: diffuser-eval
scene: walker2d-medium-replay
artifact: docs/eval-walker2d-medium-replay-extendable-diffuser-return-15.json docs/eval-walker2d-medium-replay-extendable-diffuser-return-full-3.json
seconds: 321
threads: 1
host_cpus: 2
git_commit: b7405ac
finished: 2026-12-24T07:02:23Z
return: 10.6 +- 1.2 over 15 seeds
return-full: 5.0 +- 1.5 over 3 seeds
