stage: diffuser-eval
scene: maze2d-giant
artifact: docs/eval-maze2d-giant-extendable-diffuser-single-200.json docs/eval-maze2d-giant-extendable-diffuser-multi-200.json docs/eval-maze2d-giant-extendable-diffuser-single-paper-200.json docs/eval-maze2d-giant-extendable-diffuser-multi-paper-200.json
seconds: 78
threads: 1
host_cpus: 2
git_commit: d4b1b2b
finished: 2026-12-24T20:31:04Z
single: 22.3 +- 3.6 over 200 seeds
multi: 29.8 +- 4.1 over 200 seeds
single-paper: 18.9 +- 3.3 over 200 seeds
multi-paper: 27.1 +- 3.9 over 200 seeds
