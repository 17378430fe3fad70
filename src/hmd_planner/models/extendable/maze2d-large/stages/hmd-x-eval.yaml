stage: hmd-x-eval
scene: maze2d-large
artifact: docs/eval-maze2d-large-extendable-hmd-x-single-200.json docs/eval-maze2d-large-extendable-hmd-x-multi-200.json docs/eval-maze2d-large-extendable-hmd-x-single-paper-200.json docs/eval-maze2d-large-extendable-hmd-x-multi-paper-200.json
seconds: 335
threads: 1
host_cpus: 2
git_commit: 59d442d
finished: 2026-12-24T13:02:52Z
single: 166.4 +- 4.1 over 200 seeds
multi: 165.9 +- 4.2 over 200 seeds
single-paper: 141.6 +- 5.4 over 200 seeds
multi-paper: 151.2 +- 5.2 over 200 seeds
