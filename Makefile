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

.PHONY: deps build test demo bench collect stats reference-scores docs clean

deps:
	@bash $(ROOT)/scripts/install-deps

build: deps
	@bash $(ROOT)/scripts/build -j2

test: build
	@bash $(ROOT)/scripts/run-tests

# Until the planner lands (issue 4), the demo shows the simulator and its data pipeline.
demo: build
	@mkdir -p $(ROOT)/data
	@$(ENV) && $(DEVEL)/hmd_sim/hmd_collect --scene maze2d-large --kind base --n 100000 --seed 0 --out $(ROOT)/data/demo-large-base.bag
	@$(ENV) && $(DEVEL)/hmd_sim/hmd_dataset_stats $(ROOT)/data/demo-large-base.bag --png $(ROOT)/data/demo-large-base.png

bench: build
	@$(ENV) && bash $(ROOT)/scripts/bench

collect: build
	@mkdir -p $(dir $(OUT))
	@$(ENV) && $(DEVEL)/hmd_sim/hmd_collect --scene $(SCENE) --kind $(KIND) --n $(N) --seed $(SEED) --out $(OUT)

stats: build
	@$(ENV) && $(DEVEL)/hmd_sim/hmd_dataset_stats $(BAG) $(if $(PNG),--png $(PNG))

reference-scores: build
	@$(ENV) && $(DEVEL)/hmd_sim/hmd_reference_scores --scene $(SCENE) --episodes 100 --seed 0

docs: build
	@bash $(ROOT)/scripts/make-dataset-docs

clean:
	rm -rf $(ROOT)/catkin_ws/build $(ROOT)/catkin_ws/devel
