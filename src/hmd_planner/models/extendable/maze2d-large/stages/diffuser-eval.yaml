stage: diffuser-eval
scene: maze2d-large
artifact: docs/eval-maze2d-large-extendable-diffuser-single-200.json docs/eval-maze2d-large-extendable-diffuser-multi-200.json
seconds: 16
threads: 1
host_cpus: 2
git_commit: f930e6d
finished: 2026-12-21T10:12:46Z
single: 62.5 +- 6.6 over 200 seeds
multi: 97.4 +- 7.4 over 200 seeds
