# hmd_ros: every target installs missing Debian packages and builds first.
SHELL := /bin/bash
ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
ENV := source $(ROOT)/scripts/env.sh
DEVEL := $(ROOT)/catkin_ws/devel/lib

SCENE ?= maze2d-large
KIND ?= base
N ?= 1000000
SEED ?= 0
OUT ?= $(ROOT)/data/$(SCENE)-$(KIND).bag

STRATEGY ?= linear
ROUNDS ?= 5
BASE ?= $(ROOT)/data/$(SCENE)-base.bag
PTE_MODELS ?= $(ROOT)/src/hmd_pte/models/$(SCENE)-pte
# OUT's default names collect's bag; the other targets use OUT only when it is given, so that
# `make eval` or `make rviz-snapshot` never writes over a dataset.
OUT_GIVEN = $(filter command line,$(origin OUT))
PTE_OUT = $(if $(OUT_GIVEN),$(OUT),$(ROOT)/data/$(SCENE)-pte-$(STRATEGY))

.PHONY: deps build test demo train eval bench collect stats reference-scores docs clean pte reproduce reproduce-status check-rows \
	rviz-snapshot lint policy

deps:
	@bash $(ROOT)/scripts/install-deps

build: deps
	@bash $(ROOT)/scripts/build -j2

test: build
	@bash $(ROOT)/scripts/run-tests

# clang-format and clang-tidy over every package source (~40 min on two cores).
lint: build
	@bash $(ROOT)/scripts/lint

DEMO_SEED ?= 0
DEMO_CANDIDATES ?= 8
MODEL ?= $(ROOT)/src/hmd_planner/models/maze2d-large-hmd
SEEDS ?= 200
TASK ?=

# One episode through sim + planner + controller nodes, headless, shipped model:
# make demo [SCENE=maze2d-large|hopper|walker2d|kitchen] [TASK=partial|mixed] [MODEL=<planner dir>]
# [DEMO_SEED=0]; Maze2D keeps the best of DEMO_CANDIDATES plans per request (1: the paper protocol).
MODEL_GIVEN = $(filter command line environment,$(origin MODEL))
demo: build
	@SCENE=$(SCENE) TASK=$(TASK) bash $(ROOT)/scripts/demo "$(if $(MODEL_GIVEN),$(MODEL))" $(DEMO_SEED) $(DEMO_CANDIDATES)

# Train a whole planner: make train SCENE=maze2d-large PLANNER=diffuser|hd|hmd DATA=<bag,...> OUT=<dir>
#   (recipes written to OUT/recipes/, resumable; THREADS=2 STEP_SCALE=1)
# or one network from a recipe: make train CONFIG=src/hmd_planner/config/<recipe>.yaml [RESUME=1]
train: build
ifdef CONFIG
	@$(ENV) && $(DEVEL)/hmd_planner/hmd_train --config $(CONFIG) $(if $(RESUME),--resume)
else
	@bash $(ROOT)/scripts/train-planner $(SCENE) $(or $(PLANNER),$(error PLANNER=diffuser|hd|hmd or CONFIG=<recipe> is required)) \
	  $(or $(DATA),$(ROOT)/data/$(SCENE)-standard.bag) $(if $(OUT_GIVEN),$(OUT),$(ROOT)/models/$(SCENE)-$(PLANNER))
endif

# SAC policy for a locomotion scene, resumable (rerun to continue; STAGE bounds one invocation):
#   make policy SCENE=hopper|walker2d [STEPS=1000000] [STAGE=<steps>] [OUT=data/policies/<scene>-sac]
#   [THREADS=1]. Progress with rate, ETA and the latest evaluation return; eval.csv, train.csv,
#   actors/actor-<step>.pt and checkpoint/ in OUT.
POLICY_OUT = $(if $(OUT_GIVEN),$(OUT),$(ROOT)/data/policies/$(SCENE)-sac)
policy: build
	@$(ENV) && $(DEVEL)/hmd_planner/hmd_policy --scene $(SCENE) --out $(POLICY_OUT) \
	  --steps $(or $(STEPS),1000000) --threads $(or $(THREADS),1) $(if $(STAGE),--stage-steps $(STAGE))

# Score a planner without ROS: make eval MODEL=<planner dir> SEEDS=200 [TASK=single|multi|return]
#   [CONTROLLER=pd|actions|idm] [CANDIDATES=<n>] [OUT=<file.json>] [PNG=<one episode.png>]; the
#   scene comes from the model, the task defaults to the scene's first (Maze2D single, locomotion
#   return), CANDIDATES (plans per request, per goal span) to the planner.yaml's.
eval: build
	@$(ENV) && $(DEVEL)/hmd_planner/hmd_eval --planner $(MODEL) --seeds $(SEEDS) $(if $(TASK),--task $(TASK)) \
		$(if $(CONTROLLER),--controller $(CONTROLLER)) $(if $(CANDIDATES),--candidates $(CANDIDATES)) \
		$(if $(PNG),--png $(PNG)) $(if $(OUT_GIVEN),--out $(OUT))

bench: build
	@$(ENV) && bash $(ROOT)/scripts/bench

# rviz under Xvfb: make rviz-snapshot [SCENE=maze2d-large|hopper|walker2d|kitchen] [SEED=7] [OUT=png];
# saves rviz's window (the Maze2D demo's plan levels, a walker under random actions, or the kitchen) into
# docs/ (rviz-maze2d-large-levels.png, rviz-<scene>.png).
rviz-snapshot: build
	@$(ENV) && SCENE=$(SCENE) SEED=$(or $(SEED),0) bash $(ROOT)/scripts/rviz-snapshot $(if $(OUT_GIVEN),$(OUT))

# Datasets: make collect SCENE=<scene> KIND=<kind> [N=1000000] [SEED=0] [OUT=data/<scene>-<kind>.bag]
#   Maze2D KIND=base|standard (waypoint expert); hopper|walker2d KIND=random|medium|medium-replay|
#   expert|medium-expert, each optionally -segments (10-step pieces), from the committed SAC actors;
#   kitchen KIND=partial|mixed|complete[-segments] (scripted demonstrator, N defaults to 137000).
LOCOMOTION_SCENES := hopper walker2d
collect: build
	@mkdir -p $(dir $(OUT))
ifneq ($(filter $(SCENE),$(LOCOMOTION_SCENES)),)
	@$(ENV) && $(DEVEL)/hmd_planner/hmd_collect_policy --scene $(SCENE) --kind $(KIND) --n $(N) --seed $(SEED) --out $(OUT)
else ifeq ($(SCENE),kitchen)
	@$(ENV) && $(DEVEL)/hmd_sim/hmd_collect_kitchen --scene $(SCENE) --kind $(KIND) --n $(if $(filter file,$(origin N)),137000,$(N)) --seed $(SEED) --out $(OUT)
else
	@$(ENV) && $(DEVEL)/hmd_sim/hmd_collect --scene $(SCENE) --kind $(KIND) --n $(N) --seed $(SEED) --out $(OUT)
endif

stats: build
	@$(ENV) && $(DEVEL)/hmd_sim/hmd_dataset_stats $(BAG) $(if $(PNG),--png $(PNG))

reference-scores: build
	@$(ENV) && $(DEVEL)/hmd_sim/hmd_reference_scores --scene $(SCENE) --episodes 100 --seed 0

docs: build
	@bash $(ROOT)/scripts/make-dataset-docs

# Progressive Trajectory Extension: make pte SCENE=<scene> STRATEGY=linear|exponential ROUNDS=5
#   BASE=<D0 bag> PTE_MODELS=<dir with stitcher/ and inverse_dynamics/ [and reward/]> OUT=<run dir>
#   [STITCHES=2000 | TRANSITIONS=1000000] [PTE_CONFIG=src/hmd_pte/config/<family>-pte.yaml]. A
#   PTE_CONFIG gives the family's settings (locomotion: exponential, 3 rounds of 1M transitions,
#   10-step bridges); STRATEGY, ROUNDS, STITCHES, TRANSITIONS given beside it override the file.
#   Rerunning resumes at the first incomplete round.
pte: build
	@$(ENV) && $(DEVEL)/hmd_pte/hmd_pte --scene $(SCENE) --base $(BASE) --models $(PTE_MODELS) --out $(PTE_OUT) \
	  $(if $(PTE_CONFIG),--config $(PTE_CONFIG) $(if $(filter command line,$(origin STRATEGY)),--strategy $(STRATEGY)) \
	    $(if $(filter command line,$(origin ROUNDS)),--rounds $(ROUNDS)),--strategy $(STRATEGY) --rounds $(ROUNDS)) \
	  $(if $(STITCHES),--stitches $(STITCHES)) $(if $(TRANSITIONS),--transitions $(TRANSITIONS))

# The seed's extendable tables for one scene, in stages of at most about an hour or two on one
# core whose models are committed (scripts/reproduce): make reproduce SCENE=maze2d-large|
#   maze2d-giant|maze2d-xxlarge (Table 1) or SCENE=hopper|walker2d KIND=medium-replay|medium|
#   medium-expert or SCENE=kitchen KIND=partial|mixed (Table 2) [ROW=diffuser|diffuser-x|hd-x|
#   hmd-x] [STAGES=n] [COMMIT=1]; SCENE=maze2d-large KIND=standard is the standard-data table at
#   Table 1's geometry and budget (ROW=diffuser|hd|hmd). Run two
#   ROWs side by side to use both cores. make reproduce-status SCENE=... lists the stages and the
#   budget left.
REPRODUCE_SCENE = $(if $(filter hopper walker2d kitchen,$(SCENE)),$(SCENE)-$(KIND),$(SCENE)$(if $(filter standard,$(KIND)),-standard))
reproduce: build
	@ROW=$(ROW) STAGES=$(STAGES) COMMIT=$(COMMIT) bash $(ROOT)/scripts/reproduce $(REPRODUCE_SCENE)

reproduce-status:
	@bash $(ROOT)/scripts/reproduce $(REPRODUCE_SCENE) status

# Whether the committed models still score what their committed JSONs say: each evaluated table
# row's first CHECK_SEEDS seeds rerun with the JSON's protocol (scripts/check-rows; ROWS=hmd-x for
# one row kind). About 10 s to 30 s per row and seed.
CHECK_SEEDS ?= 1
check-rows: build
	@python3 $(ROOT)/scripts/check-rows --seeds $(CHECK_SEEDS) $(if $(ROWS),--rows $(ROWS))

clean:
	rm -rf $(ROOT)/catkin_ws/build $(ROOT)/catkin_ws/devel
