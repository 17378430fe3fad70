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

.PHONY: deps build test bench collect stats reference-scores docs clean

deps:
	@bash $(ROOT)/scripts/install-deps

build: deps
	@bash $(ROOT)/scripts/build -j2

test: build
	@bash $(ROOT)/scripts/run-tests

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
