stage: hd-x-eval
scene: walker2d-medium
artifact: docs/eval-walker2d-medium-extendable-hd-x-return-15.json
seconds: 181
threads: 1
host_cpus: 2
git_commit: 6fc312a
finished: 2026-12-21T10:46:58Z
return: 10.1 +- 0.2 over 15 seeds
