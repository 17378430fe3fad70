stage: diffuser-eval
scene: maze2d-xxlarge
artifact: docs/eval-maze2d-xxlarge-extendable-diffuser-single-200.json docs/eval-maze2d-xxlarge-extendable-diffuser-multi-200.json docs/eval-maze2d-xxlarge-extendable-diffuser-single-paper-200.json docs/eval-maze2d-xxlarge-extendable-diffuser-multi-paper-200.json
seconds: 77
threads: 1
host_cpus: 2
git_commit: 59d442d
finished: 2026-12-24T13:03:54Z
single: 13.5 +- 3.0 over 200 seeds
multi: 35.3 +- 4.2 over 200 seeds
single-paper: 12.7 +- 2.8 over 200 seeds
multi-paper: 34.3 +- 4.0 over 200 seeds
