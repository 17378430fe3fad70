# PTE settings of walker2d on 10-step segments: the locomotion family's (which hopper runs) with
# three changes, bridge states projected onto the observation's velocity clip and the joints'
# ranges, bridges judged between the data's own ends, and two rounds:
#   make pte SCENE=walker2d PTE_CONFIG=src/hmd_pte/config/walker2d-pte.yaml BASE=... PTE_MODELS=...
# 39% of walker2d-medium's D0 states carry a velocity exactly at the clip (+-10: the feet's
# angular velocities), so sampled bridges overshoot it by the sampler's noise; checked as
# sampled, half the refusals were for it, rounds 1 and 2 kept 9.7% and 13.8% of their stitches
# and round 3 ran at about 39 transitions/s (clipped: 13.2%, 16.6%; docs/pte-locomotion.md).
# The env clips its own observations the same way.
# 42% of D0's segments start or end with a foot past its +-45 deg stop by more than the state
# check's tolerance (MuJoCo's soft limits let it pass by up to 0.69 rad): with the ends checked
# those segments were never sources or targets and the rounds kept one leg's gait phases (right
# knee at its stop in 81% of round 2's states, left knee 25%; D0 51% / 50%). Judged between the
# data's ends, with free states clamped into the joints' ranges: 64% / 71% of the stitches tried
# are kept and the knees are at their stops in 71% / 53% of round 2's states.
# Round 3 (S = T = round 2's 17k trajectories) finds no target within delta for 92% of its
# sources: it kept 523 stitches in 345,088 tries and stopped. Round 2's trajectories (55-64
# steps) hold every row's window (Diffuser-X 32 states, the HD-X / HM-Diffuser-X top level's 29
# steps), so walker2d's -X rows train on rounds 1-2.
extends: locomotion-pte.yaml
rounds: 2
stitch:
  clip_to_observation_bounds: true
  clip_to_state_box: true
  check_end_states: false
