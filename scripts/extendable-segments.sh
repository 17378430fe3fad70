# Sourced by scripts/reproduce (after scripts/recipes.sh): the seed's Table 2 rows whose D0 is a
# dataset's 10-step segments, for one scene and dataset SCENE-KIND: locomotion (hopper-medium,
# walker2d-medium-expert, ...) and Franka Kitchen (kitchen-partial, kitchen-mixed).
# Callers set: scene (the tag), work, threads, seeds, step_scale, rounds, d0_transitions,
# pte_transitions, pte_models, models, docs, full_scale, bin.
#
# D0 is the dataset's 10-step segments (the parent episodes withheld); the -X rows train on the
# union of the Exponential PTE rounds grown from them (src/hmd_pte/config/<scene>-<kind>-pte.yaml,
# else <scene>-pte.yaml, else <family>-pte.yaml: minimum lengths 20 / 40 / 80, each round the
# standard dataset's size: 1M transitions for locomotion, 137k for Kitchen). Every row plans for
# return, guided by a value head of its own windows:
#   Diffuser (D0)   flat, 8 states + actions (the longest window a 10-step segment holds)
#   Diffuser-X      flat, 32 states + actions (Diffuser's locomotion horizon)
#   HD-X            high 8 states 4 steps apart (29 steps), low 8 states pinned at 0 and 4
#   HM-Diffuser-X   one U-Net for the seed's Gym-MuJoCo levels j = (1, 4), 8-state windows
# The dense level of locomotion's HM-Diffuser-X learns from D0 and the jumpy one from the rounds
# (data per level). Diffuser rows and locomotion's HM-Diffuser-X act through their planned
# actions, HD-X and Kitchen's HM-Diffuser-X through inverse dynamics on the plan. All replan
# every step with 16 guided candidates and DDIM 5 (the lighter protocol); the Diffuser rows add a
# few seeds of Diffuser's own (64 candidates, DDPM 20).
#
# Budget: BUDGET_CORE_HOURS (default 1) of diffusion training per planner (HD's two U-Nets share
# it 50 / 50) and VALUE_CORE_HOURS (default 0.5) for each row's value head, converted to steps
# with the rates measured here at one thread with the other core training (batch 32, hmd_train
# on the hopper-medium rounds; docs/reproduce.md states them; Kitchen's 69 channels against
# hopper's 14 change only the first and last convolutions); inverse dynamics and the PTE models
# are apart. The rates predate training's one-exponential Mish (2026-12-23); the steps stay as
# budgeted, so every row of a table is at equal steps whenever it trained.

extendable_geometry() {
  case "$1" in
    hopper-medium|hopper-medium-replay|hopper-medium-expert|walker2d-medium|walker2d-medium-replay|walker2d-medium-expert)
      segment_family=locomotion; default_transitions=1000000; termination_penalty=-100
      # HM-Diffuser-X's data per level: its dense level learns states and actions from D0's
      # segments (the demonstrator's own actions) and acts on them, its jumpy level learns the
      # 29-step structure only the rounds hold. On the rounds alone (their actions partly the
      # stitcher's IDM labels) every planner fell within ~300 steps: hopper-medium-expert 26.4
      # planning actions, 29.8 through inverse dynamics, 69.1 so (docs/locomotion-planning.md).
      hmd_dense_on_d0=1 ;;
    kitchen-partial|kitchen-mixed)
      # D4RL's pool size; a demonstration's last step is its end, not a failure: no penalty.
      # Kitchen's HM-Diffuser-X keeps the states-only recipe and inverse dynamics its rows were
      # scored with (docs/kitchen.md).
      segment_family=kitchen; default_transitions=137000; termination_penalty=0; hmd_dense_on_d0=0 ;;
    *) echo "scene '$1' is not an extendable segments scene: expected hopper-<kind> or walker2d-<kind> with kind medium-replay, medium or medium-expert, or kitchen-partial or kitchen-mixed" >&2
       return 2 ;;
  esac
  env_scene="${1%%-*}"
  dataset_kind="${1#*-}"
  # The most specific PTE settings file there is: the dataset's (hopper-medium's, which pins
  # the settings its committed rounds were made with), the scene's (hopper's, walker2d's, each
  # extending the family's), else the family's. Its top-level rounds are the scene's default
  # ROUNDS (locomotion 3, walker2d 2: docs/pte-locomotion.md).
  local config_dir="$root/src/hmd_pte/config"
  pte_config="$config_dir/$1-pte.yaml"
  [[ -f "$pte_config" ]] || pte_config="$config_dir/$env_scene-pte.yaml"
  [[ -f "$pte_config" ]] || pte_config="$config_dir/$segment_family-pte.yaml"
  default_rounds="$(sed -n 's/^rounds: *\([0-9][0-9]*\).*/\1/p' "$pte_config")"
  [[ -n "$default_rounds" ]] || { echo "$pte_config: no top-level 'rounds: <n>'" >&2; return 2; }
  # Locomotion episodes are scored on the return task; Kitchen on the dataset's task set.
  eval_task=return
  [[ "$segment_family" == kitchen ]] && eval_task="$dataset_kind"
  default_pte_models="$root/src/hmd_pte/models/$1-segments-pte"
  default_models="$root/src/hmd_planner/models/extendable/$1"; table_page="pte-table-$1.md"
  table_rows="diffuser diffuser-x hd-x hmd-x"
  budget="${BUDGET_CORE_HOURS:-1}"
  value_budget="${VALUE_CORE_HOURS:-0.5}"
  budget_note=", $value_budget for each value head"
  local hours
  for hours in "$budget" "$value_budget"; do
    [[ "$hours" =~ ^[0-9]+(\.[0-9]+)?$ ]] || { echo "BUDGET_CORE_HOURS / VALUE_CORE_HOURS is '$hours': expected a number of core-hours" >&2; return 2; }
  done
  # Diffuser's own protocol for a few seeds beside the lighter one; its batch is a knob only so
  # that a quick pass of the pipeline can shrink it.
  full_seeds="${FULL_PROTOCOL_SEEDS:-3}"
  full_candidates="${FULL_PROTOCOL_CANDIDATES:-64}"
  local count
  for count in "$full_seeds" "$full_candidates"; do
    [[ "$count" =~ ^[1-9][0-9]*$ ]] || { echo "FULL_PROTOCOL_SEEDS / FULL_PROTOCOL_CANDIDATES is '$count': expected a positive integer" >&2; return 2; }
  done
  # steps/s at one thread, batch 32, the other core training.
  rate_diffuser=19.7; rate_diffuser_x=14.1; rate_hd_high=17.6; rate_hd_low=23.3; rate_hmd=21.9
  rate_value=33.0; rate_value_x=19.7; rate_value_jumpy=37.6
  hd_high_share=0.5
  budget_steps() { python3 -c "print(max(500, int(round($1 * 3600 * $2 / 500.0)) * 500))"; }
  diffuser_steps=$(budget_steps "$budget" "$rate_diffuser")
  diffuser_x_steps=$(budget_steps "$budget" "$rate_diffuser_x")
  hd_high_steps=$(budget_steps "$budget * $hd_high_share" "$rate_hd_high")
  hd_low_steps=$(budget_steps "$budget * (1 - $hd_high_share)" "$rate_hd_low")
  hmd_steps=$(budget_steps "$budget" "$rate_hmd")
  value_steps=$(budget_steps "$value_budget" "$rate_value")
  value_x_steps=$(budget_steps "$value_budget" "$rate_value_x")
  value_jumpy_steps=$(budget_steps "$value_budget" "$rate_value_jumpy")
  # The committed hopper-medium stitcher's recipe (17 min on one core).
  stitcher_steps=20000; stitcher_hours=0.3
  eval_hours=0.6
  jumpy_span=29  # the steps an 8-state window 4 apart covers: the -X rows' value horizon
}

define_stages() {
  add_data_stages 1 0.25
  add_network_stages diffuser diffusion "$diffuser_steps" "$budget" 1
  add_network_stages diffuser value "$value_steps" "$value_budget" 1
  add_stage diffuser-heads diffuser heads 0 0
  add_stage diffuser-eval diffuser eval 0 "$eval_hours"
  add_network_stages diffuser-x diffusion "$diffuser_x_steps" "$budget" 1
  add_network_stages diffuser-x value "$value_x_steps" "$value_budget" 1
  add_stage diffuser-x-heads diffuser-x heads 0 0
  add_stage diffuser-x-eval diffuser-x eval 0 "$eval_hours"
  add_network_stages hd-x high "$hd_high_steps" "$(python3 -c "print($budget * $hd_high_share)")" 1
  add_network_stages hd-x low "$hd_low_steps" "$(python3 -c "print($budget * (1 - $hd_high_share))")" 1
  add_network_stages hd-x value "$value_jumpy_steps" "$value_budget" 1
  add_stage hd-x-heads hd-x heads 0 0.02
  add_stage hd-x-eval hd-x eval 0 "$eval_hours"
  add_network_stages hmd-x diffusion "$hmd_steps" "$budget" 1
  add_network_stages hmd-x value "$value_jumpy_steps" "$value_budget" 1
  add_stage hmd-x-heads hmd-x heads 0 0.02
  add_stage hmd-x-eval hmd-x eval 0 "$eval_hours"
  table_targets="diffuser:diffusion=$(steps "$diffuser_steps"),diffuser:value=$(steps "$value_steps"),diffuser-x:diffusion=$(steps "$diffuser_x_steps"),diffuser-x:value=$(steps "$value_x_steps"),hd-x:high=$(steps "$hd_high_steps"),hd-x:low=$(steps "$hd_low_steps"),hd-x:value=$(steps "$value_jumpy_steps"),hmd-x:diffusion=$(steps "$hmd_steps"),hmd-x:value=$(steps "$value_jumpy_steps")"
}

pte_union() {  # the Exponential rounds 1..R the -X planners train on
  echo "[$(seq -f "$work/pte-exponential/round-%02g.bag" -s ', ' 1 "$rounds")]"
}

row_datasets() {  # row_datasets ROW: what a row trains on
  if [[ "$1" == diffuser ]]; then echo "[$work/d0.bag]"; else pte_union; fi
}

locomotion_trainer() {  # locomotion_trainer STEPS: recipes.sh's trainer at batch 32 (or trainer_batch)
  trainer_yaml "$(steps "$1")" "${trainer_batch:-32}" 5.0e-4
}

# locomotion_diffusion OUT DATA STEPS NUM_LEVELS LEVELS_YAML [DIFFUSION_FIELDS]: a diffusion
# recipe on the 20-step schedule Diffuser uses for locomotion (x0 prediction, no clipping: the
# data is Gaussian-normalised), U-Net base 32 x (unet_mults, default 1, 2, 4).
locomotion_diffusion() {
  cat <<YAML
kind: diffusion
out: $1
datasets: $2
normalizer: gaussian
network:
  unet: {base_dim: 32, dim_mults: [${unet_mults:-1, 2, 4}], kernel_size: 5, num_levels: $4}
  diffusion: {n_steps: 20, predict_epsilon: false, clip_denoised: false${6:-}}
$5
$(locomotion_trainer "$3")
YAML
}

level_yaml() {  # level_yaml LEVEL HORIZON STRIDE INCLUDE_ACTIONS [CONDITIONS]: one entry of levels
  printf '    - level: %s\n      window: {horizon: %s, stride: %s, include_actions: %s}\n' "$1" "$2" "$3" "$4"
  if [[ -n "${5:-}" ]]; then printf '      conditions: %s\n' "$5"; fi
}

# locomotion_value OUT DATA STEPS HORIZON STRIDE INCLUDE_ACTIONS [RETURN_HORIZON]: Diffuser's
# value head (discount 0.997, termination penalty -100 for a fall), its target the return to the
# end of the training trajectory, or with RETURN_HORIZON K the return of the K steps from the
# window's first (the -X rows: a stitched trajectory ends where its last target happened to end,
# so a return to its end mostly measures how much of it is left; docs/locomotion-planning.md).
locomotion_value() {
  cat <<YAML
kind: value
out: $1
datasets: $2
normalizer: gaussian
network:
  value: {horizon: $4, stride: $5, include_actions: $6, base_dim: 32, dim_mults: [1, 2, 4]}
  diffusion: {n_steps: 20}
  discount: 0.997
  termination_penalty: $termination_penalty
  return_horizon: ${7:-0}
$(locomotion_trainer "$3")
YAML
}

# write_row_recipes ROW OUT DATASETS: every recipe of one table row into OUT/recipes/ (the
# networks at the row's full budget; stages train them with --steps).
write_row_recipes() {
  local row="$1" out="$2" data="$3" r="$2/recipes"
  mkdir -p "$r"
  case "$row" in
    diffuser|diffuser-x)
      local horizon=8 total=$diffuser_steps value_total=$value_steps
      if [[ "$row" == diffuser-x ]]; then horizon=32; total=$diffuser_x_steps; value_total=$value_x_steps; fi
      locomotion_diffusion "$out/diffusion" "$data" "$total" 0 "  condition: start
  levels:
$(level_yaml 0 "$horizon" 1 true)" ", action_weight: 10" > "$r/diffusion.yaml"
      # D0's segments are the trajectories (10 steps): their end is the episode's horizon here.
      local return_horizon=0
      [[ "$row" == diffuser-x ]] && return_horizon=$horizon
      locomotion_value "$out/value" "$data" "$value_total" "$horizon" 1 true "$return_horizon" > "$r/value.yaml" ;;
    hd-x)
      locomotion_diffusion "$out/high" "$data" "$hd_high_steps" 0 "  levels:
$(level_yaml 0 8 4 false "[[0]]")" > "$r/high.yaml"
      locomotion_diffusion "$out/low" "$data" "$hd_low_steps" 0 "  levels:
$(level_yaml 0 8 1 false "[[0, 4]]")" > "$r/low.yaml"
      locomotion_value "$out/value" "$data" "$value_jumpy_steps" 8 4 false "$jumpy_span" > "$r/value.yaml"
      locomotion_idm "$out/inverse_dynamics" "$data" > "$r/inverse_dynamics.yaml" ;;
    hmd-x)
      local actions=false dense_data="" weight=""
      if (( hmd_dense_on_d0 )); then
        actions=true weight=", action_weight: 10" dense_data="
      datasets: [$work/d0.bag]"
      fi
      locomotion_diffusion "$out/diffusion" "$data" "$hmd_steps" 2 "  levels:
$(level_yaml 1 8 1 "$actions" "[[0], [0, 4]]")$dense_data
$(level_yaml 2 8 4 "$actions" "[[0]]")" "$weight" > "$r/diffusion.yaml"
      locomotion_value "$out/value" "$data" "$value_jumpy_steps" 8 4 "$actions" "$jumpy_span" > "$r/value.yaml"
      if (( ! hmd_dense_on_d0 )); then
        locomotion_idm "$out/inverse_dynamics" "$data" > "$r/inverse_dynamics.yaml"
      fi ;;
    *) echo "row '$row' is unknown: expected diffuser, diffuser-x, hd-x or hmd-x" >&2; return 2 ;;
  esac
}

locomotion_idm() {  # locomotion_idm OUT DATA: (s_t, s_t+1) -> a_t, the segments' recipe
  cat <<YAML
kind: inverse_dynamics
out: $1
datasets: $2
normalizer: gaussian
network: {hidden: [256, 256]}
trainer: {steps: $(steps 20000), batch: 256, learning_rate: 1.0e-3, ema_start: 500, log_every: 500, checkpoint_every: 5000, seed: 0, threads: $threads}
YAML
}

row_head_recipes() {  # row_head_recipes ROW OUT: the small heads trained after the networks
  case "$1" in
    hd-x) echo "$2/recipes/inverse_dynamics.yaml" ;;
    hmd-x) if (( ! hmd_dense_on_d0 )); then echo "$2/recipes/inverse_dynamics.yaml"; fi ;;
  esac
}

# write_row_planner_yaml ROW DIR: the lighter evaluation protocol (16 guided candidates, DDIM 5,
# Diffuser's guide settings for locomotion), a decision every step.
write_row_planner_yaml() {
  local scene="$env_scene"  # planner.yaml names the simulator scene, not the table's tag
  local guide="guide: {scale: 0.1, n_guide_steps: 2, t_stopgrad: 2, scale_grad_by_std: true}
sampler: ddim
steps: 5
candidates: 16"
  case "$1" in
    diffuser|diffuser-x) planner_yaml "$2" diffuser "diffusion: diffusion
value: value
$guide" ;;
    hd-x) planner_yaml "$2" hd "high: high
low: low
value: value
inverse_dynamics: inverse_dynamics
jump: 4
top_intervals: 7
$guide" ;;
    hmd-x)
      local idm_line="inverse_dynamics: inverse_dynamics
"
      (( hmd_dense_on_d0 )) && idm_line=""  # it acts on its dense level's own actions
      planner_yaml "$2" hmd "diffusion: diffusion
value: value
${idm_line}strides: [1, 4]
top_intervals: 7
window: 8
$guide" ;;
  esac
}

# The scene's PTE models when none are committed: the stitcher over whole 10-step segments
# (the committed hopper-medium one's recipe) and the heads PTE uses (inverse dynamics, reward).
write_stitcher_recipe() {
  mkdir -p "$1/recipes"
  local unet_mults="1, 2" trainer_batch=64
  locomotion_diffusion "$1/stitcher" "$2" "$stitcher_steps" 0 "  levels:
$(level_yaml 0 10 1 false "[[0], [0, 9], [0, 8, 9], [0, 7, 8, 9], [0, 6, 7, 8, 9]]")" \
    > "$1/recipes/stitcher.yaml"
  echo "$1/recipes/stitcher.yaml"
}
write_pte_head_recipes() {  # Kitchen's rewards are labelled from the states: no reward head
  mkdir -p "$1/recipes"
  locomotion_idm "$1/inverse_dynamics" "$2" > "$1/recipes/inverse_dynamics.yaml"
  echo "$1/recipes/inverse_dynamics.yaml"
  if [[ "$segment_family" == locomotion ]]; then
    locomotion_idm "$1/reward" "$2" | sed 's/^kind: inverse_dynamics/kind: reward/' > "$1/recipes/reward.yaml"
    echo "$1/recipes/reward.yaml"
  fi
}

run_data_stage() {  # run_data_stage NAME WHAT TO STARTED
  local name="$1" what="$2" to="$3" started="$4" recipe head
  case "$what" in
    d0)
      if [[ "$segment_family" == kitchen ]]; then
        "$bin/hmd_sim/hmd_collect_kitchen" --scene kitchen --kind "$dataset_kind-segments" \
          --n "$d0_transitions" --seed 0 --threads 2 --out "$work/d0.bag"
      else
        local n_flag=()
        # medium-expert is medium then expert, N each (D4RL's 2M); the default is the dataset's own.
        if [[ "$dataset_kind" != medium-expert || -n "${D0_TRANSITIONS:-}" ]]; then n_flag=(--n "$d0_transitions"); fi
        if [[ "$dataset_kind" == medium-replay ]]; then
          # medium-replay is the SAC run's own buffer, which lives only on the machine that ran it.
          local buffer="$root/data/policies/$env_scene-sac/checkpoint/buffer.bin"
          [[ -f "$buffer" ]] || { echo "reproduce: $buffer is missing: run make policy SCENE=$env_scene STAGE=200000 first (docs/locomotion-datasets.md)" >&2; return 1; }
          n_flag+=(--buffer "$buffer")
        fi
        "$bin/hmd_planner/hmd_collect_policy" --scene "$env_scene" --kind "$dataset_kind-segments" \
          "${n_flag[@]}" --seed 0 --out "$work/d0.bag"
      fi
      touch "$work/.done-d0" ;;
    pte)
      # Two threads always: the rounds' bits depend on the thread count (docs/reproduce.md).
      "$bin/hmd_pte/hmd_pte" --scene "$env_scene" --config "$pte_config" \
        --rounds "$rounds" --base "$work/d0.bag" --models "$pte_models" --out "$work/pte-exponential" \
        --transitions "$pte_transitions" --threads 2
      touch "$work/.done-pte" ;;
    stitcher)
      recipe=$(write_stitcher_recipe "$work/models/pte" "[$work/d0.bag]")
      train_stage "$recipe" "$work/models/pte/stitcher" "$pte_models/stitcher" "$to"
      record_stage "$name" "$pte_models/stitcher" "$started" "steps: $to"
      commit_network_stage "$name" stitcher "reproduce $scene: stage $name (stitcher to step $to, fp16)" "$pte_models" ;;
    heads)
      for recipe in $(write_pte_head_recipes "$work/models/pte" "[$work/d0.bag]"); do
        head=$(basename "$recipe" .yaml)
        train "$recipe"
        "$bin/hmd_planner/hmd_pack_model" --in "$work/models/pte/$head" --out "$pte_models/$head" --dtype fp16
      done
      record_stage "$name" "$pte_models" "$started"
      commit_paths "reproduce $scene: stage $name (PTE inverse dynamics and reward heads, fp16)" "$pte_models" "$models/stages/$name.yaml" ;;
  esac
}

# The evaluations of a row: the lighter protocol, and for the Diffuser rows Diffuser's own
# ("<task>-full").
eval_tasks() {  # eval_tasks ROW
  case "$1" in
    diffuser|diffuser-x) echo "$eval_task $eval_task-full" ;;
    *) echo "$eval_task" ;;
  esac
}

eval_seeds() { if [[ "$1" == *-full ]]; then echo "$full_seeds"; else echo "$seeds"; fi; }
eval_doc_json() { echo "$docs/eval-$scene-extendable-$1-$2-$(eval_seeds "$2").json"; }  # ROW TASK
eval_work_json() { echo "$work/eval-$1-$2-$(eval_seeds "$2").json"; }  # ROW TASK

eval_row() {  # eval_row ROW: the row's evaluations on the committed planner, JSON and log into docs
  local row="$1" task out protocol
  for task in $(eval_tasks "$row"); do
    out=$(eval_work_json "$row" "$task")
    # A stage killed during its second evaluation keeps the first: this machine wrote it after
    # every file of the planner it scored (a retrained row's files are newer, so it reruns).
    # One killed during an evaluation keeps its finished episodes in "$out.tmp.episodes", which
    # hmd_eval resumes from (a retrained planner's files hash differently, so it starts over).
    if [[ -f "$out" && -z "$(find -L "$models/$row" -type f -newer "$out" -print -quit)" ]]; then
      echo "== $out: kept, newer than every file of $models/$row"
    else
      protocol=(--seeds "$seeds")
      [[ "$task" == *-full ]] && protocol=(--seeds "$full_seeds" --candidates "$full_candidates" --sampler ddpm --steps 20)
      "$bin/hmd_planner/hmd_eval" --planner "$models/$row" --task "$eval_task" "${protocol[@]}" \
        --threads "$threads" --out "$out.tmp" | tee "$work/eval-$row-$task.log"
      mv "$out.tmp" "$out"
    fi
    if (( full_scale )); then cp "$out" "$(eval_doc_json "$row" "$task")"; fi
  done
}

write_table() {
  "$root/scripts/extendable-table" "$scene" "$models" "$docs" "$budget" "$table_targets" \
    "value=$value_budget,seeds=$seeds,full_seeds=$full_seeds,rounds=$rounds"
}
