stage: hmd-x-eval
scene: maze2d-large
artifact: docs/eval-maze2d-large-extendable-hmd-x-single-200.json docs/eval-maze2d-large-extendable-hmd-x-multi-200.json docs/eval-maze2d-large-extendable-hmd-x-single-paper-200.json docs/eval-maze2d-large-extendable-hmd-x-multi-paper-200.json
seconds: 376
threads: 1
host_cpus: 2
git_commit: 7a6be0d
finished: 2026-12-24T02:29:21Z
single: 166.4 +- 4.1 over 200 seeds
multi: 163.4 +- 4.5 over 200 seeds
single-paper: 142.5 +- 5.4 over 200 seeds
multi-paper: 150.6 +- 5.3 over 200 seeds
