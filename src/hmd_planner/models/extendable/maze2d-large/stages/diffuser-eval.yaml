stage: diffuser-eval
scene: maze2d-large
artifact: docs/eval-maze2d-large-extendable-diffuser-single-200.json docs/eval-maze2d-large-extendable-diffuser-multi-200.json docs/eval-maze2d-large-extendable-diffuser-single-paper-200.json docs/eval-maze2d-large-extendable-diffuser-multi-paper-200.json
seconds: 73
threads: 1
host_cpus: 2
git_commit: 31771ee
finished: 2026-12-24T00:44:19Z
single: 82.5 +- 7.3 over 200 seeds
multi: 103.1 +- 7.6 over 200 seeds
single-paper: 62.5 +- 6.6 over 200 seeds
multi-paper: 97.4 +- 7.4 over 200 seeds
