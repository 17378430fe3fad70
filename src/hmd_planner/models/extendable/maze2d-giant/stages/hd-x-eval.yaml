stage: hd-x-eval
scene: maze2d-giant
artifact: docs/eval-maze2d-giant-extendable-hd-x-single-200.json docs/eval-maze2d-giant-extendable-hd-x-multi-200.json docs/eval-maze2d-giant-extendable-hd-x-single-paper-200.json docs/eval-maze2d-giant-extendable-hd-x-multi-paper-200.json
seconds: 802
threads: 1
host_cpus: 2
git_commit: 85ee17a
finished: 2026-12-24T18:20:35Z
single: 40.6 +- 2.8 over 200 seeds
multi: 43.3 +- 2.9 over 200 seeds
single-paper: 40.6 +- 3.0 over 200 seeds
multi-paper: 42.1 +- 3.1 over 200 seeds
