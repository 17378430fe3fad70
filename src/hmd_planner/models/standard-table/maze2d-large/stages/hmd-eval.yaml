stage: hmd-eval
scene: maze2d-large-standard
artifact: docs/eval-maze2d-large-standard-table-hmd-single-200.json docs/eval-maze2d-large-standard-table-hmd-multi-200.json
seconds: 20
threads: 1
host_cpus: 2
git_commit: ec2fdf4
finished: 2026-12-23T19:31:29Z
single: 124.5 +- 6.2 over 200 seeds
multi: 157.2 +- 6.2 over 200 seeds
