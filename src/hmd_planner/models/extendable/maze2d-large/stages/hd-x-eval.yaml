stage: hd-x-eval
scene: maze2d-large
artifact: docs/eval-maze2d-large-extendable-hd-x-single-200.json docs/eval-maze2d-large-extendable-hd-x-multi-200.json docs/eval-maze2d-large-extendable-hd-x-single-paper-200.json docs/eval-maze2d-large-extendable-hd-x-multi-paper-200.json
seconds: 648
threads: 1
host_cpus: 2
git_commit: f1b4a3b
finished: 2026-12-24T01:00:50Z
single: 99.7 +- 3.4 over 200 seeds
multi: 128.4 +- 5.0 over 200 seeds
single-paper: 84.4 +- 4.4 over 200 seeds
multi-paper: 114.3 +- 5.5 over 200 seeds
