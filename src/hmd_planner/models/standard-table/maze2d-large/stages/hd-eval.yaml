stage: hd-eval
scene: maze2d-large-standard
artifact: docs/eval-maze2d-large-standard-table-hd-single-200.json docs/eval-maze2d-large-standard-table-hd-multi-200.json docs/eval-maze2d-large-standard-table-hd-single-paper-200.json docs/eval-maze2d-large-standard-table-hd-multi-paper-200.json
seconds: 423
threads: 1
host_cpus: 2
git_commit: 7e60c81
finished: 2026-12-24T00:42:55Z
single: 104.5 +- 3.3 over 200 seeds
multi: 115.5 +- 4.1 over 200 seeds
single-paper: 100.6 +- 3.8 over 200 seeds
multi-paper: 115.3 +- 4.5 over 200 seeds
