stage: hmd-x-eval
scene: maze2d-xxlarge
artifact: docs/eval-maze2d-xxlarge-extendable-hmd-x-single-200.json docs/eval-maze2d-xxlarge-extendable-hmd-x-multi-200.json
seconds: 61
threads: 1
host_cpus: 2
git_commit: 365d4ff
finished: 2026-12-22T13:22:49Z
single: 13.9 +- 3.0 over 200 seeds
multi: 20.7 +- 3.3 over 200 seeds
