# PTE settings of hopper-medium's extendable table: the locomotion family's as they were when its
# rounds and its four committed rows were made (the ends checked, bridges as sampled), so that
# `make reproduce SCENE=hopper KIND=medium` regenerates the same rounds. hopper's other datasets
# take hopper-pte.yaml.
extends: locomotion-pte.yaml
rounds: 3  # the family's; scripts/reproduce reads the default ROUNDS from this line
