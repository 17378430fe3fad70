stage: hd-x-eval
scene: maze2d-xxlarge
artifact: docs/eval-maze2d-xxlarge-extendable-hd-x-single-200.json docs/eval-maze2d-xxlarge-extendable-hd-x-multi-200.json docs/eval-maze2d-xxlarge-extendable-hd-x-single-paper-200.json docs/eval-maze2d-xxlarge-extendable-hd-x-multi-paper-200.json
seconds: 926
threads: 1
host_cpus: 2
git_commit: 5d6124b
finished: 2026-12-24T11:55:25Z
single: 29.5 +- 3.6 over 200 seeds
multi: 20.0 +- 2.6 over 200 seeds
single-paper: 24.2 +- 3.4 over 200 seeds
multi-paper: 16.6 +- 2.2 over 200 seeds
