stage: hmd-x-eval
scene: maze2d-xxlarge
artifact: docs/eval-maze2d-xxlarge-extendable-hmd-x-single-200.json docs/eval-maze2d-xxlarge-extendable-hmd-x-multi-200.json docs/eval-maze2d-xxlarge-extendable-hmd-x-single-paper-200.json docs/eval-maze2d-xxlarge-extendable-hmd-x-multi-paper-200.json
seconds: 700
threads: 1
host_cpus: 2
git_commit: df00c45
finished: 2026-12-24T09:48:21Z
single: 29.0 +- 3.6 over 200 seeds
multi: 32.5 +- 3.6 over 200 seeds
single-paper: 22.4 +- 3.4 over 200 seeds
multi-paper: 28.0 +- 3.4 over 200 seeds
