stage: hd-eval
scene: maze2d-large-standard
artifact: docs/eval-maze2d-large-standard-table-hd-single-200.json docs/eval-maze2d-large-standard-table-hd-multi-200.json
seconds: 48
threads: 1
host_cpus: 2
git_commit: 0580a7c
finished: 2026-12-23T22:50:32Z
single: 100.6 +- 3.8 over 200 seeds
multi: 115.3 +- 4.5 over 200 seeds
