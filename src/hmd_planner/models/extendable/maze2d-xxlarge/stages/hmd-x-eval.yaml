stage: hmd-x-eval
scene: maze2d-xxlarge
artifact: docs/eval-maze2d-xxlarge-extendable-hmd-x-single-200.json docs/eval-maze2d-xxlarge-extendable-hmd-x-multi-200.json docs/eval-maze2d-xxlarge-extendable-hmd-x-single-paper-200.json docs/eval-maze2d-xxlarge-extendable-hmd-x-multi-paper-200.json
seconds: 847
threads: 1
host_cpus: 2
git_commit: 20bf662
finished: 2026-12-24T13:22:12Z
single: 30.4 +- 3.7 over 200 seeds
multi: 31.9 +- 3.6 over 200 seeds
single-paper: 23.2 +- 3.5 over 200 seeds
multi-paper: 24.9 +- 3.2 over 200 seeds
