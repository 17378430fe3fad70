# Sourced by scripts/reproduce (after scripts/recipes.sh): the extendable table's plan geometry,
# training budget and recipes per scene. Callers set: scene, work, threads, step_scale, rounds.

# Spans cover each scene's longest expert path (Large 520 steps, Giant 848, XXLarge 1,065): the
# HM-Diffuser top level (top intervals x the last stride), HD's high level (x its jump of 15)
# and Diffuser's flat horizon. Windows are top + 2 states, multiples of 4 (the U-Net halves
# twice). Diffuser on D0 plans 128 states, the longest window every D0 trajectory holds.
#
# Budget: BUDGET_CORE_HOURS (default 3) of diffusion training per planner, on one thread,
# converted to steps with the rates measured here at one thread with the other core busy, as
# when two rows train side by side (steps/s, batch 64, 300-400 steps of each recipe on the
# Large rounds; the Giant and XXLarge rates are scaled by window length until measured): HD's
# high and low U-Nets share it (60 / 40), the heads are apart.
extendable_geometry() {
  case "$1" in
    maze2d-large)  # 38 x 15 = 570 >= 520
      strides=(1 5 15); top=38; hd_top=38; flat=528
      rate_hmd=7.9; rate_hd_high=7.1; rate_hd_low=12.0; rate_diffuser_x=0.70; rate_diffuser=2.7 ;;
    maze2d-giant)  # 22 x 45 = 990 >= 848; HD 58 x 15 = 870
      strides=(1 5 15 45); top=22; hd_top=58; flat=852
      rate_hmd=12.0; rate_hd_high=5.0; rate_hd_low=12.0; rate_diffuser_x=0.43; rate_diffuser=2.7 ;;
    maze2d-xxlarge)  # 26 x 45 = 1170 >= 1065; HD 74 x 15 = 1110
      strides=(1 5 15 45); top=26; hd_top=74; flat=1068
      rate_hmd=10.5; rate_hd_high=3.9; rate_hd_low=12.0; rate_diffuser_x=0.35; rate_diffuser=2.7 ;;
    *) echo "scene '$1' is not an extendable Maze2D scene: expected maze2d-large, maze2d-giant or maze2d-xxlarge" >&2
       return 2 ;;
  esac
  window=$((top + 2)); hd_window=$((hd_top + 2)); d0_flat=128
  budget="${BUDGET_CORE_HOURS:-3}"
  [[ "$budget" =~ ^[0-9]+(\.[0-9]+)?$ ]] || { echo "BUDGET_CORE_HOURS is '$budget': expected a number of core-hours" >&2; return 2; }
  hd_high_share=0.6
  # Multiples of 600 steps, so that two or three stages split them evenly.
  budget_steps() { python3 -c "print(max(600, int(round($budget * $1 * 3600 * $2 / 600.0)) * 600))"; }
  hmd_steps=$(budget_steps 1 "$rate_hmd")
  hd_high_steps=$(budget_steps "$hd_high_share" "$rate_hd_high")
  hd_low_steps=$(budget_steps "(1 - $hd_high_share)" "$rate_hd_low")
  diffuser_x_steps=$(budget_steps 1 "$rate_diffuser_x")
  diffuser_steps=$(budget_steps 1 "$rate_diffuser")
  stitcher_steps=60000; stitcher_hours=2.2  # the shipped stitchers' recipe, 7.5 steps/s
  eval_hours=0.3
}

pte_union() {  # the Linear rounds 1..R the -X planners train on
  echo "[$(seq -f "$work/pte-linear/round-%02g.bag" -s ', ' 1 "$rounds")]"
}

hmd_levels_yaml() {  # one level per stride; a level pins its parent's subgoals every ratio states
  local count=${#strides[@]} k conditions
  for ((k = 1; k <= count; ++k)); do
    if ((k < count)); then
      conditions="[[0, $top], $(list 0 "$window" $((strides[k] / strides[k - 1])))]"
    else
      conditions="[[0, $top]]"
    fi
    printf '    - level: %d\n      window: {horizon: %d, stride: %d, include_actions: false}\n      conditions: %s\n' \
      "$k" "$window" "${strides[k - 1]}" "$conditions"
  done
}

join_list() { local IFS=,; echo "[$*]" | sed 's/,/, /g'; }

# write_row_recipes ROW OUT DATASETS: every recipe of one table row into OUT/recipes/ (the
# diffusion networks at the row's full budget; stages train them part way with --steps).
write_row_recipes() {
  local row="$1" out="$2" data="$3" r="$2/recipes" spans=() s
  mkdir -p "$r"
  case "$row" in
    diffuser|diffuser-x)
      local horizon=$flat total=$diffuser_x_steps
      if [[ "$row" == diffuser ]]; then horizon=$d0_flat; total=$diffuser_steps; fi
      diffusion_recipe "$out/diffusion" "$data" 0 "    - level: 0
      window: {horizon: $horizon, stride: 1, include_actions: true}
      conditions: [[0, $((horizon - 1))]]" "$(steps "$total")" > "$r/diffusion.yaml" ;;
    hd-x)
      diffusion_recipe "$out/high" "$data" 0 "    - level: 0
      window: {horizon: $hd_window, stride: 15, include_actions: false}
      conditions: [[0, $hd_top]]" "$(steps "$hd_high_steps")" > "$r/high.yaml"
      diffusion_recipe "$out/low" "$data" 0 "    - level: 0
      window: {horizon: 20, stride: 1, include_actions: false}
      conditions: [[0, 15]]" "$(steps "$hd_low_steps")" > "$r/low.yaml"
      head_recipe inverse_dynamics "$out/inverse_dynamics" "$data" "" > "$r/inverse_dynamics.yaml" ;;
    hmd-x)
      for s in "${strides[@]}"; do spans+=($((top * s))); done
      diffusion_recipe "$out/diffusion" "$data" "${#strides[@]}" "$(hmd_levels_yaml)" "$(steps "$hmd_steps")" \
        "validity: {strides: $(join_list "${strides[@]}"), top_intervals: $top, window: $window, pairs: 32, seed: 1000000, steps: 10}" \
        > "$r/diffusion.yaml"
      head_recipe depth "$out/depth" "$data" ", level_spans: $(join_list "${spans[@]}")" > "$r/depth.yaml"
      head_recipe inverse_dynamics "$out/inverse_dynamics" "$data" "" > "$r/inverse_dynamics.yaml" ;;
    *) echo "row '$row' is unknown: expected diffuser, diffuser-x, hd-x or hmd-x" >&2; return 2 ;;
  esac
}

row_head_recipes() {  # row_head_recipes ROW OUT: the small heads trained after the diffusion stages
  case "$1" in
    hd-x) echo "$2/recipes/inverse_dynamics.yaml" ;;
    hmd-x) echo "$2/recipes/depth.yaml $2/recipes/inverse_dynamics.yaml" ;;
  esac
}

# write_row_planner_yaml ROW DIR: what loads the committed networks (DDIM 10 with eta 1, the
# sampler every shipped Maze2D planner uses).
write_row_planner_yaml() {
  case "$1" in
    diffuser|diffuser-x) planner_yaml "$2" diffuser "diffusion: diffusion
sampler: ddim
steps: 10
eta: 1.0" ;;
    hd-x) planner_yaml "$2" hd "high: high
low: low
inverse_dynamics: inverse_dynamics
jump: 15
top_intervals: $hd_top
sampler: ddim
steps: 10
eta: 1.0" ;;
    hmd-x) planner_yaml "$2" hmd "diffusion: diffusion
depth: depth
inverse_dynamics: inverse_dynamics
strides: $(join_list "${strides[@]}")
top_intervals: $top
window: $window
sampler: ddim
steps: 10
eta: 1.0" ;;
  esac
}

# The PTE stitcher (80-state windows of D0 with its tail conditions) and inverse dynamics, the
# recipe of the shipped Large and XXLarge stitchers; echo the recipe's path.
write_stitcher_recipe() {
  local out="$1" data="$2" tail_cond
  tail_cond() { python3 -c "print([0] + list(range(80 - $1, 80)))"; }
  mkdir -p "$out/recipes"
  diffusion_recipe "$out/stitcher" "$data" 0 "    - level: 0
      window: {horizon: 80, stride: 1, include_actions: false}
      conditions: [[0], [0, 79], $(tail_cond 4), $(tail_cond 8), $(tail_cond 16)]" \
    "$(steps "$stitcher_steps")" > "$out/recipes/stitcher.yaml"
  echo "$out/recipes/stitcher.yaml"
}
write_pte_head_recipe() {
  mkdir -p "$1/recipes"
  head_recipe inverse_dynamics "$1/inverse_dynamics" "$2" "" > "$1/recipes/inverse_dynamics.yaml"
  echo "$1/recipes/inverse_dynamics.yaml"
}
