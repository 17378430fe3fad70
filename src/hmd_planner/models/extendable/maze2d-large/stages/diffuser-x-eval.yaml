stage: diffuser-x-eval
scene: maze2d-large
artifact: docs/eval-maze2d-large-extendable-diffuser-x-single-200.json docs/eval-maze2d-large-extendable-diffuser-x-multi-200.json
seconds: 344
threads: 1
host_cpus: 2
git_commit: 22fa21a
finished: 2026-12-18T02:11:49Z
single: 17.1 +- 4.5 over 200 seeds
multi: 34.4 +- 5.3 over 200 seeds
