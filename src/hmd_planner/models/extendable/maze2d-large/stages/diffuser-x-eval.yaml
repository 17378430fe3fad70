stage: diffuser-x-eval
scene: maze2d-large
artifact: docs/eval-maze2d-large-extendable-diffuser-x-single-200.json docs/eval-maze2d-large-extendable-diffuser-x-multi-200.json docs/eval-maze2d-large-extendable-diffuser-x-single-paper-200.json docs/eval-maze2d-large-extendable-diffuser-x-multi-paper-200.json
seconds: 250
threads: 1
host_cpus: 2
git_commit: aa6ace0
finished: 2026-12-24T00:48:41Z
single: 12.0 +- 4.1 over 200 seeds
multi: 30.3 +- 5.1 over 200 seeds
single-paper: 17.1 +- 4.5 over 200 seeds
multi-paper: 34.4 +- 5.3 over 200 seeds
