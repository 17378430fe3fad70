# Sourced by scripts/train-planner and scripts/reproduce: writes training recipes and planner.yaml
# files and runs hmd_train on them. Callers set: scene, bin (catkin devel/lib), threads,
# step_scale (multiplies every step count).

# Plan geometry per Maze2D scene: top intervals of the jumpy level (stride 15) and Diffuser's flat
# horizon (the original Diffuser horizons for U-Maze, Medium and Large; one that covers the top
# span for the extendable mazes). The U-Net halves a window twice: window = top + 2 and the flat
# horizon must be multiples of 4.
scene_geometry() {
  case "$1" in
    maze2d-umaze) top=10; flat=128 ;;   # 150 steps
    maze2d-medium) top=18; flat=256 ;;  # 270
    maze2d-large) top=26; flat=384 ;;   # 390
    maze2d-giant) top=34; flat=512 ;;   # 510 >= 500
    maze2d-xxlarge) top=54; flat=780 ;; # 810 >= 780
    *) echo "scene '$1' has no plan geometry: expected maze2d-umaze, maze2d-medium, maze2d-large, maze2d-giant or maze2d-xxlarge" >&2
       return 2 ;;
  esac
  window=$((top + 2))
  # HD's high level and HM-Diffuser's top level share the top intervals on the standard data;
  # HM-Diffuser learns and plans the goal at the window's end alone, one plan per request.
  strides=(1 5 15); hd_top=$top; hd_window=$window; goal_intervals=("$top"); plans=1
  diffuser_total=100000; hd_high_total=100000; hd_low_total=60000; hmd_total=200000
}

steps() { python3 -c "print(max(1, int($1 * ${step_scale:-1})))"; }
list() { python3 -c "print('[' + ', '.join(str(i) for i in range($1, $2, $3)) + ']')"; }

train() {  # train RECIPE: a fresh run, or --resume when a checkpoint exists
  local out; out=$(sed -n 's/^out: //p' "$1")
  if [[ -d "$out/checkpoint" ]]; then "$bin/hmd_planner/hmd_train" --config "$1" --resume
  else "$bin/hmd_planner/hmd_train" --config "$1"; fi
}

trainer_yaml() {  # trainer_yaml STEPS BATCH LR
  echo "trainer: {steps: $1, batch: $2, learning_rate: $3, ema_decay: 0.995, ema_start: 1000, ema_every: 10, grad_clip: 1.0, log_every: 100, checkpoint_every: 2000, seed: 0, threads: ${threads:-2}}"
}

head_recipe() {  # head_recipe KIND OUT DATASETS EXTRA_NETWORK_FIELDS
  cat <<YAML
kind: $1
out: $2
datasets: $3
normalizer: limits
network: {hidden: [256, 256]$4}
trainer: {steps: $(steps 4000), batch: 256, learning_rate: 1.0e-3, ema_start: 500, log_every: 200, checkpoint_every: 2000, seed: 0, threads: ${threads:-2}}
YAML
}

# Windows come from the collector's continuous streams (trajectories: joined): cut at every arrival,
# the standard legs (mean 221 steps on Large) hold few of the 384-406-step windows the top levels
# and flat Diffuser need; legs that do not continue one another (D0, PTE rounds) stay apart.
diffusion_recipe() {  # diffusion_recipe OUT DATASETS NUM_LEVELS LEVELS_YAML STEPS [EXTRA_YAML]
  cat <<YAML
kind: diffusion
out: $1
datasets: $2
normalizer: limits
trajectories: joined
network:
  unet: {base_dim: 32, dim_mults: [1, 2, 4], kernel_size: 5, num_levels: $3}
  diffusion: {n_steps: 256, predict_epsilon: false, clip_denoised: true}
  levels:
$4
${6:-}
$(trainer_yaml "$5" 64 5.0e-4)
YAML
}

planner_yaml() {  # planner_yaml DIR KIND BODY
  mkdir -p "$1"
  printf 'format: hmd_planner/1\nkind: %s\nscene: %s\n%s\n' "$2" "$scene" "$3" > "$1/planner.yaml"
}

# One level per stride; a level pins its parent's subgoals every ratio states. The goal is pinned
# at each of goal_intervals (one drawn per batch), so that the planner can sample the top level
# at each of those spans; the lower levels draw the refinement pattern as often as all the goal
# pins together.
hmd_levels_yaml() {
  local count=${#strides[@]} k conditions goal pins="" refine
  for goal in "${goal_intervals[@]}"; do pins+="[0, $goal], "; done
  for ((k = 1; k <= count; ++k)); do
    if ((k < count)); then
      refine=$(list 0 "$window" $((strides[k] / strides[k - 1])))
      conditions="[$pins"
      for goal in "${goal_intervals[@]}"; do conditions+="$refine, "; done
      conditions="${conditions%, }]"
    else
      conditions="[${pins%, }]"
    fi
    printf '    - level: %d\n      window: {horizon: %d, stride: %d, include_actions: false}\n      conditions: %s\n' \
      "$k" "$window" "${strides[k - 1]}" "$conditions"
  done
}

join_list() { local IFS=,; echo "[$*]" | sed 's/,/, /g'; }

# write_planner_recipes PLANNER OUT DATASETS: the recipes of one planner into OUT/recipes/, echoing
# their paths in training order. The geometry and step totals come from the caller's variables
# (scene_geometry sets them for the standard data, extendable_geometry for the extendable
# table): flat and diffuser_total (Diffuser); hd_window, hd_top, hd_high_total, hd_low_total (HD,
# jump 15); strides, top, window, goal_intervals and hmd_total (HM-Diffuser).
write_planner_recipes() {
  local planner="$1" out="$2" data="$3" r="$2/recipes" spans=() s
  mkdir -p "$r"
  case "$planner" in
    diffuser)
      diffusion_recipe "$out/diffusion" "$data" 0 "    - level: 0
      window: {horizon: $flat, stride: 1, include_actions: true}
      conditions: [[0, $((flat - 1))]]" "$(steps "$diffuser_total")" > "$r/diffusion.yaml"
      echo "$r/diffusion.yaml" ;;
    hd)
      diffusion_recipe "$out/high" "$data" 0 "    - level: 0
      window: {horizon: $hd_window, stride: 15, include_actions: false}
      conditions: [[0, $hd_top]]" "$(steps "$hd_high_total")" > "$r/high.yaml"
      diffusion_recipe "$out/low" "$data" 0 "    - level: 0
      window: {horizon: 20, stride: 1, include_actions: false}
      conditions: [[0, 15]]" "$(steps "$hd_low_total")" > "$r/low.yaml"
      head_recipe inverse_dynamics "$out/inverse_dynamics" "$data" "" > "$r/inverse_dynamics.yaml"
      printf '%s\n' "$r/high.yaml" "$r/low.yaml" "$r/inverse_dynamics.yaml" ;;
    hmd)
      for s in "${strides[@]}"; do spans+=($((top * s))); done
      diffusion_recipe "$out/diffusion" "$data" "${#strides[@]}" "$(hmd_levels_yaml)" "$(steps "$hmd_total")" \
        "validity: {strides: $(join_list "${strides[@]}"), top_intervals: $top, window: $window, pairs: 32, seed: 1000000, steps: 10}" \
        > "$r/diffusion.yaml"
      head_recipe depth "$out/depth" "$data" ", level_spans: $(join_list "${spans[@]}")" > "$r/depth.yaml"
      head_recipe inverse_dynamics "$out/inverse_dynamics" "$data" "" > "$r/inverse_dynamics.yaml"
      printf '%s\n' "$r/diffusion.yaml" "$r/depth.yaml" "$r/inverse_dynamics.yaml" ;;
    *) echo "planner '$planner' is unknown: expected diffuser, hd or hmd" >&2; return 2 ;;
  esac
}

# write_planner_yaml PLANNER OUT: the planner.yaml that loads what write_planner_recipes trained
# (the same geometry variables).
# eta 1.0: every DDIM step draws DDPM's posterior noise, as the ancestral sampling of Diffuser and
# HD does; deterministic DDIM (eta 0) scored 20 points lower single-task on Large (docs/results-maze2d-large.md).
# Where the geometry sets several goal_intervals, HM-Diffuser plans each span; plans is how many
# plans a request samples, the most feasible kept: Diffuser and HD sample that many candidates,
# HM-Diffuser plans / spans per span. escalate_infeasible: where the depth head's level plans
# through a wall, HM-Diffuser plans again one level up and keeps the more feasible plan (Large's
# extendable row: +2.5 Multi2D, single-task unchanged at 12 plans; XXLarge loses 3.1 Multi2D at
# one plan; docs/reproduce.md, "Escalation adopted").
write_planner_yaml() {
  local spans=${#goal_intervals[@]} per_plan="" per_span=""
  if ((plans % spans)); then
    echo "plans ($plans) must be a multiple of the goal spans ($spans)" >&2; return 2
  fi
  if ((plans > 1)); then per_plan=$'\n'"candidates: $plans"; fi
  if ((spans > 1)); then per_span=$'\n'"goal_intervals: $(join_list "${goal_intervals[@]}")"; fi
  if ((plans / spans > 1)); then per_span+=$'\n'"candidates: $((plans / spans))"; fi
  case "$1" in
    diffuser) planner_yaml "$2" diffuser "diffusion: diffusion
sampler: ddim
steps: 10
eta: 1.0$per_plan" ;;
    hd) planner_yaml "$2" hd "high: high
low: low
inverse_dynamics: inverse_dynamics
jump: 15
top_intervals: $hd_top
sampler: ddim
steps: 10
eta: 1.0$per_plan" ;;
    hmd) planner_yaml "$2" hmd "diffusion: diffusion
depth: depth
inverse_dynamics: inverse_dynamics
strides: $(join_list "${strides[@]}")
top_intervals: $top
window: $window
sampler: ddim
steps: 10
eta: 1.0
escalate_infeasible: true$per_span" ;;
  esac
}
