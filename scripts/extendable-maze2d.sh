# Sourced by scripts/reproduce (after scripts/recipes.sh): the extendable Maze2D table's plan
# geometry, training budget, stages and recipes per scene, and the standard-data table of Large
# (maze2d-large-standard: Diffuser, HD and HM-Diffuser on the standard dataset at the extendable
# table's geometry and budget, so the two pages read side by side). Callers set: scene (the
# table's tag), work, threads, seeds, step_scale, rounds, d0_transitions, pte_transitions,
# pte_models, models, docs, full_scale, bin.
default_rounds=5
default_transitions=1000000

# Spans cover each scene's longest expert path (Large 520 steps, Giant 848, XXLarge 1,065): the
# HM-Diffuser top level (top intervals x the last stride), HD's high level (x its jump of 15)
# and Diffuser's flat horizon. Windows are top + 2 states, multiples of 4 (the U-Net halves
# twice). Diffuser on D0 plans 128 states, the longest window every D0 trajectory holds.
#
# Budget: BUDGET_CORE_HOURS (default 3) of diffusion training per planner, on one thread,
# converted to steps with the rates measured here at one thread with the other core busy, as
# when two rows train side by side (steps/s, batch 64, 300-400 steps of each recipe on the
# Large rounds; the Giant and XXLarge rates are scaled by window length until measured): HD's
# high and low U-Nets share it (60 / 40), the heads are apart. The rates predate training's
# one-exponential Mish (2026-12-23, ~1.6x every recipe); the steps stay as budgeted, so rows
# trained before and after it are at equal steps, and a row now trains in ~1/1.6 of the hours.
extendable_geometry() {
  env_scene="$1"; table=extendable; table_rows="diffuser diffuser-x hd-x hmd-x"; d0_kind=base
  if [[ "$1" == maze2d-large-standard ]]; then
    env_scene=maze2d-large; table=standard; table_rows="diffuser hd hmd"; d0_kind=standard
  fi
  # goal_intervals: the spans HM-Diffuser's top level learns and plans (the shortest plan as free
  # of walls as the best is kept; docs/reproduce.md, "Several goal spans"); plans: how many plans
  # every row samples per request, the most feasible kept (HM-Diffuser: plans / spans per span).
  goal_intervals=(); plans=1
  case "$env_scene" in
    maze2d-large)  # 38 x 15 = 570 >= 520
      strides=(1 5 15); top=38; hd_top=38; flat=528
      goal_intervals=(26 32 38); plans=12
      rate_hmd=7.9; rate_hd_high=7.1; rate_hd_low=12.0; rate_diffuser_x=0.70; rate_diffuser=2.7 ;;
    maze2d-giant)  # 22 x 45 = 990 >= 848; HD 58 x 15 = 870
      strides=(1 5 15 45); top=22; hd_top=58; flat=852
      goal_intervals=(15 18 22); plans=12; default_rounds=7
      rate_hmd=12.0; rate_hd_high=5.0; rate_hd_low=12.0; rate_diffuser_x=0.43; rate_diffuser=2.7 ;;
    maze2d-xxlarge)  # 26 x 45 = 1170 >= 1065; HD 74 x 15 = 1110
      strides=(1 5 15 45); top=26; hd_top=74; flat=1068
      goal_intervals=(18 22 26); plans=12; default_rounds=7
      rate_hmd=10.5; rate_hd_high=3.9; rate_hd_low=12.0; rate_diffuser_x=0.35; rate_diffuser=2.7 ;;
    *) echo "scene '$1' is not an extendable Maze2D scene: expected maze2d-large, maze2d-giant or maze2d-xxlarge (or maze2d-large-standard, the standard-data table)" >&2
       return 2 ;;
  esac
  window=$((top + 2)); hd_window=$((hd_top + 2)); d0_flat=128
  ((${#goal_intervals[@]})) || goal_intervals=("$top")
  default_pte_models="$root/src/hmd_pte/models/$env_scene-pte"
  if [[ "$table" == standard ]]; then
    default_models="$root/src/hmd_planner/models/standard-table/$env_scene"
    table_page="standard-table-$env_scene.md"; json_tag="$env_scene-standard-table"
  else
    default_models="$root/src/hmd_planner/models/extendable/$1"
    table_page="pte-table-$1.md"; json_tag="$1-extendable"
  fi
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
  # The shipped stitchers' recipe: 7.5 steps/s where they trained, 2.6-3.7 on the AVX2 machine
  # beside another training (Giant, 2026-12-21), so three stages of 20,000 keep each under 2 h.
  stitcher_steps=60000; stitcher_hours=2.2; stitcher_stages=3
  eval_hours=0.3
}

# The stage list: a network's stages share one recipe and split its steps, so that no stage takes
# much over an hour on one core. Each add_*_row adds one row's stages and its networks' budgeted
# steps to table_targets (what the page shows as "k of n steps").
add_diffuser_row() {  # add_diffuser_row ROW STEPS
  add_network_stages "$1" diffusion "$2" "$budget" 3
  add_stage "$1-heads" "$1" heads 0 0
  add_stage "$1-eval" "$1" eval 0 "$eval_hours"
  table_targets+="$1:diffusion=$(steps "$2"),"
}
add_hd_row() {  # add_hd_row ROW
  add_network_stages "$1" high "$hd_high_steps" "$(python3 -c "print($budget * $hd_high_share)")" 2
  add_network_stages "$1" low "$hd_low_steps" "$(python3 -c "print($budget * (1 - $hd_high_share))")" 1
  add_stage "$1-heads" "$1" heads 0 0.1
  add_stage "$1-eval" "$1" eval 0 "$eval_hours"
  table_targets+="$1:high=$(steps "$hd_high_steps"),$1:low=$(steps "$hd_low_steps"),"
}
add_hmd_row() {  # add_hmd_row ROW
  add_network_stages "$1" diffusion "$hmd_steps" "$budget" 3
  add_stage "$1-heads" "$1" heads 0 0.1
  add_stage "$1-eval" "$1" eval 0 "$eval_hours"
  table_targets+="$1:diffusion=$(steps "$hmd_steps"),"
}
# The standard table's only data is the standard dataset (1M transitions, seed 0); its Diffuser
# plans the flat horizon that covers the scene, as Diffuser-X does in the extendable table.
define_stages() {
  table_targets=""
  if [[ "$table" == standard ]]; then
    add_stage d0 data d0 0 0
    add_diffuser_row diffuser "$diffuser_x_steps"
    add_hd_row hd
    add_hmd_row hmd
  else
    add_data_stages "$stitcher_stages" 0.1
    add_diffuser_row diffuser "$diffuser_steps"
    add_diffuser_row diffuser-x "$diffuser_x_steps"
    add_hd_row hd-x
    add_hmd_row hmd-x
  fi
  table_targets="${table_targets%,}"
}

pte_union() {  # the Linear rounds 1..R the -X planners train on
  echo "[$(seq -f "$work/pte-linear/round-%02g.bag" -s ', ' 1 "$rounds")]"
}

row_datasets() {  # row_datasets ROW: what a row trains on
  if [[ "$1" == diffuser || "$table" == standard ]]; then echo "[$work/d0.bag]"; else pte_union; fi
}

# The table's rows are the standard planners on other data, with the row's geometry and budget:
# Diffuser on D0 plans d0_flat states, Diffuser-X the flat horizon that covers the scene.
row_planner() {  # row_planner ROW: the planner kind of a table row
  case "$1" in
    diffuser|diffuser-x) echo diffuser ;;
    hd|hd-x) echo hd ;;
    hmd|hmd-x) echo hmd ;;
    *) echo "row '$1' is unknown: expected one of $table_rows" >&2; return 2 ;;
  esac
}

# write_row_recipes ROW OUT DATASETS: every recipe of one table row into OUT/recipes/ (the
# diffusion networks at the row's full budget; stages train them part way with --steps).
write_row_recipes() {
  local planner flat=$flat diffuser_total=$diffuser_x_steps hd_high_total=$hd_high_steps
  local hd_low_total=$hd_low_steps hmd_total=$hmd_steps
  planner=$(row_planner "$1") || return 2
  if [[ "$1" == diffuser && "$table" == extendable ]]; then flat=$d0_flat; diffuser_total=$diffuser_steps; fi
  write_planner_recipes "$planner" "$2" "$3"
}

row_head_recipes() {  # row_head_recipes ROW OUT: the small heads trained after the diffusion stages
  case "$1" in
    hd|hd-x) echo "$2/recipes/inverse_dynamics.yaml" ;;
    hmd|hmd-x) echo "$2/recipes/depth.yaml $2/recipes/inverse_dynamics.yaml" ;;
  esac
}

# write_row_planner_yaml ROW DIR: what loads the committed networks (DDIM 10 with eta 1, the
# sampler every shipped Maze2D planner uses).
write_row_planner_yaml() {
  local planner scene="$env_scene"  # planner.yaml names the simulator scene, not the table's tag
  planner=$(row_planner "$1") || return 2
  write_planner_yaml "$planner" "$2"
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
write_pte_head_recipes() {
  mkdir -p "$1/recipes"
  head_recipe inverse_dynamics "$1/inverse_dynamics" "$2" "" > "$1/recipes/inverse_dynamics.yaml"
  echo "$1/recipes/inverse_dynamics.yaml"
}

run_data_stage() {  # run_data_stage NAME WHAT TO STARTED
  local name="$1" what="$2" to="$3" started="$4" recipe
  case "$what" in
    d0)
      "$bin/hmd_sim/hmd_collect" --scene "$env_scene" --kind "$d0_kind" --n "$d0_transitions" --seed 0 --out "$work/d0.bag"
      touch "$work/.done-d0" ;;
    pte)
      # Two threads always: the rounds' bits depend on the thread count (docs/reproduce.md).
      "$bin/hmd_pte/hmd_pte" --scene "$env_scene" --strategy linear --rounds "$rounds" --base "$work/d0.bag" \
        --models "$pte_models" --out "$work/pte-linear" --transitions "$pte_transitions" --threads 2
      touch "$work/.done-pte" ;;
    stitcher)
      recipe=$(write_stitcher_recipe "$work/models/pte" "[$work/d0.bag]")
      train_stage "$recipe" "$work/models/pte/stitcher" "$pte_models/stitcher" "$to"
      record_stage "$name" "$pte_models/stitcher" "$started" "steps: $to"
      commit_network_stage "$name" stitcher "reproduce $scene: stage $name (stitcher to step $to, fp16)" "$pte_models" ;;
    heads)
      recipe=$(write_pte_head_recipes "$work/models/pte" "[$work/d0.bag]")
      train "$recipe"
      "$bin/hmd_planner/hmd_pack_model" --in "$work/models/pte/inverse_dynamics" --out "$pte_models/inverse_dynamics" --dtype fp16
      record_stage "$name" "$pte_models/inverse_dynamics" "$started"
      commit_paths "reproduce $scene: stage $name (PTE inverse dynamics, fp16)" "$pte_models" "$models/stages/$name.yaml" ;;
  esac
}

# Every row is scored on both tasks at the table's protocol (its planner.yaml: plans per request)
# and, where that samples several plans, at the paper's one plan per request beside it
# ("<task>-paper"; HM-Diffuser then plans one per goal span).
eval_tasks() {  # eval_tasks ROW
  if ((plans > 1)); then echo "single multi single-paper multi-paper"; else echo "single multi"; fi
}
eval_doc_json() { echo "$docs/eval-$json_tag-$1-$2-$seeds.json"; }  # eval_doc_json ROW TASK
eval_work_json() { echo "$work/eval-$1-$2-$seeds.json"; }  # eval_work_json ROW TASK

eval_row() {  # eval_row ROW: every evaluation on the committed planner, JSON and log into docs
  local row="$1" task out protocol
  for task in $(eval_tasks "$row"); do
    out=$(eval_work_json "$row" "$task")
    protocol=()
    [[ "$task" == *-paper ]] && protocol=(--candidates 1)
    "$bin/hmd_planner/hmd_eval" --planner "$models/$row" --seeds "$seeds" --task "${task%-paper}" \
      "${protocol[@]}" --threads "$threads" --out "$out.tmp" | tee "$work/eval-$row-$task.log"
    mv "$out.tmp" "$out"
    if (( full_scale )); then cp "$out" "$(eval_doc_json "$row" "$task")"; fi
  done
}

write_table() {
  "$root/scripts/extendable-table" "$scene" "$models" "$docs" "$budget" "$table_targets" \
    "plans=$plans,spans=${#goal_intervals[@]},rounds=$rounds"
}
