stage: diffuser-x-eval
scene: maze2d-xxlarge
artifact: docs/eval-maze2d-xxlarge-extendable-diffuser-x-single-200.json docs/eval-maze2d-xxlarge-extendable-diffuser-x-multi-200.json docs/eval-maze2d-xxlarge-extendable-diffuser-x-single-paper-200.json docs/eval-maze2d-xxlarge-extendable-diffuser-x-multi-paper-200.json
seconds: 516
threads: 1
host_cpus: 2
git_commit: 71a1bb1
finished: 2026-12-24T15:01:11Z
single: 1.4 +- 1.2 over 200 seeds
multi: 7.3 +- 2.1 over 200 seeds
single-paper: 1.9 +- 1.3 over 200 seeds
multi-paper: 8.9 +- 2.5 over 200 seeds
