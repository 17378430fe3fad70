stage: hmd-x-eval
scene: maze2d-giant
artifact: docs/eval-maze2d-giant-extendable-hmd-x-single-200.json docs/eval-maze2d-giant-extendable-hmd-x-multi-200.json docs/eval-maze2d-giant-extendable-hmd-x-single-paper-200.json docs/eval-maze2d-giant-extendable-hmd-x-multi-paper-200.json
seconds: 937
threads: 1
host_cpus: 2
git_commit: 544fb1b
finished: 2026-12-24T18:02:42Z
single: 61.5 +- 3.7 over 200 seeds
multi: 61.4 +- 4.0 over 200 seeds
single-paper: 52.5 +- 3.7 over 200 seeds
multi-paper: 57.6 +- 4.1 over 200 seeds
