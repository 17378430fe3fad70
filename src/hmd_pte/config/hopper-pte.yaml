# PTE settings of hopper on 10-step segments: the locomotion family's, with bridges judged
# between the data's own ends and their free states clamped into the joints' ranges and the
# velocity clip (SceneAdapter::stateBox), as walker2d-pte.yaml:
#   make pte SCENE=hopper PTE_CONFIG=src/hmd_pte/config/hopper-pte.yaml BASE=... PTE_MODELS=...
# 11.1% of hopper-medium-expert's 199,109 D0 segments start and 11.9% end with a joint past its
# range by more than the state check's tolerance (MuJoCo's soft limits); checked, those segments
# could never be sources or targets (docs/pte-locomotion.md). hopper-medium keeps the family's
# settings, with which its committed rounds and rows were made (hopper-medium-pte.yaml).
extends: locomotion-pte.yaml
rounds: 3  # the family's; scripts/reproduce reads the default ROUNDS from this line
stitch:
  clip_to_state_box: true
  check_end_states: false
