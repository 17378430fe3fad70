stage: diffuser-eval
scene: maze2d-large-standard
artifact: docs/eval-maze2d-large-standard-table-diffuser-single-200.json docs/eval-maze2d-large-standard-table-diffuser-multi-200.json docs/eval-maze2d-large-standard-table-diffuser-single-paper-200.json docs/eval-maze2d-large-standard-table-diffuser-multi-paper-200.json
seconds: 245
threads: 1
host_cpus: 2
git_commit: 515b44d
finished: 2026-12-24T00:34:41Z
single: 13.8 +- 4.3 over 200 seeds
multi: 27.9 +- 5.0 over 200 seeds
single-paper: 17.1 +- 4.6 over 200 seeds
multi-paper: 33.7 +- 5.5 over 200 seeds
