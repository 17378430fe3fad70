stage: diffuser-eval
scene: walker2d-medium-expert
artifact: docs/eval-walker2d-medium-expert-extendable-diffuser-return-15.json docs/eval-walker2d-medium-expert-extendable-diffuser-return-full-3.json
seconds: 984
threads: 1
host_cpus: 2
git_commit: 46a2c40
finished: 2026-12-23T15:38:35Z
return: 77.8 +- 7.6 over 15 seeds
return-full: 23.7 +- 4.5 over 3 seeds
