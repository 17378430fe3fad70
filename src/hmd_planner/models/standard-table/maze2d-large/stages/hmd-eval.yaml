stage: hmd-eval
scene: maze2d-large-standard
artifact: docs/eval-maze2d-large-standard-table-hmd-single-200.json docs/eval-maze2d-large-standard-table-hmd-multi-200.json docs/eval-maze2d-large-standard-table-hmd-single-paper-200.json docs/eval-maze2d-large-standard-table-hmd-multi-paper-200.json
seconds: 304
threads: 1
host_cpus: 2
git_commit: 6b7ae38
finished: 2026-12-24T01:30:09Z
single: 176.1 +- 4.3 over 200 seeds
multi: 191.8 +- 4.4 over 200 seeds
single-paper: 143.2 +- 6.1 over 200 seeds
multi-paper: 168.7 +- 5.8 over 200 seeds
