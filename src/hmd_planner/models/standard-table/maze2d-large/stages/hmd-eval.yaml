stage: hmd-eval
scene: maze2d-large-standard
artifact: docs/eval-maze2d-large-standard-table-hmd-single-200.json docs/eval-maze2d-large-standard-table-hmd-multi-200.json docs/eval-maze2d-large-standard-table-hmd-single-paper-200.json docs/eval-maze2d-large-standard-table-hmd-multi-paper-200.json
seconds: 289
threads: 1
host_cpus: 2
git_commit: 0eec37b
finished: 2026-12-24T13:07:50Z
single: 176.1 +- 4.3 over 200 seeds
multi: 194.1 +- 4.1 over 200 seeds
single-paper: 143.8 +- 6.1 over 200 seeds
multi-paper: 171.7 +- 5.4 over 200 seeds
