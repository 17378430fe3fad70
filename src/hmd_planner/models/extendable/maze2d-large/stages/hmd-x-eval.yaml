stage: hmd-x-eval
scene: maze2d-large
artifact: docs/eval-maze2d-large-extendable-hmd-x-{single,multi}-200.json
seconds: 154
threads: 1
host_cpus: 2
git_commit: af25852
finished: 2026-12-17T11:57:05Z
single: 92.1 +- 6.3 over 200 seeds
multi: 133.4 +- 6.1 over 200 seeds
