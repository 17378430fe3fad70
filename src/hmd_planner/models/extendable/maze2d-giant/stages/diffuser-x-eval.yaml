stage: diffuser-x-eval
scene: maze2d-giant
artifact: docs/eval-maze2d-giant-extendable-diffuser-x-single-200.json docs/eval-maze2d-giant-extendable-diffuser-x-multi-200.json docs/eval-maze2d-giant-extendable-diffuser-x-single-paper-200.json docs/eval-maze2d-giant-extendable-diffuser-x-multi-paper-200.json
seconds: 396
threads: 1
host_cpus: 2
git_commit: 67afa21
finished: 2026-12-24T20:48:03Z
single: 1.1 +- 1.2 over 200 seeds
multi: 10.2 +- 2.5 over 200 seeds
single-paper: 0.6 +- 1.0 over 200 seeds
multi-paper: 10.0 +- 2.5 over 200 seeds
