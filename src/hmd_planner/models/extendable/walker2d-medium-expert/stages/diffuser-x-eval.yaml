stage: diffuser-x-eval
scene: walker2d-medium-expert
artifact: docs/eval-walker2d-medium-expert-extendable-diffuser-x-return-15.json docs/eval-walker2d-medium-expert-extendable-diffuser-x-return-full-3.json
seconds: 1642
threads: 1
host_cpus: 2
git_commit: f2a2780
finished: 2026-12-23T18:15:06Z
return: 13.2 +- 2.2 over 15 seeds
return-full: 15.4 +- 2.3 over 3 seeds
