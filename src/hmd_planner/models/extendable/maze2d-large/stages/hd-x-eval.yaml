stage: hd-x-eval
scene: maze2d-large
artifact: docs/eval-maze2d-large-extendable-hd-x-{single,multi}-200.json
seconds: 93
threads: 1
host_cpus: 2
git_commit: 28232a3
finished: 2026-12-17T13:01:37Z
single: 84.4 +- 4.4 over 200 seeds
multi: 114.3 +- 5.5 over 200 seeds
