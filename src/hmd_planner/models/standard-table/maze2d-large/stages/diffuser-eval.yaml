stage: diffuser-eval
scene: maze2d-large-standard
artifact: docs/eval-maze2d-large-standard-table-diffuser-single-200.json docs/eval-maze2d-large-standard-table-diffuser-multi-200.json
seconds: 16
threads: 1
host_cpus: 2
git_commit: 2f84652
finished: 2026-12-23T21:19:50Z
single: 17.1 +- 4.6 over 200 seeds
multi: 33.7 +- 5.5 over 200 seeds
