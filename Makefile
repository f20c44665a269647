# Set-up, tests and benchmarks. `make help` lists the targets.
SHELL := /bin/bash
PYTHON := /usr/bin/python3.11
BUILD := build
PLUGIN := $(BUILD)/plugin/libcohesive_law.so
PREFIX := $(BUILD)/prefix

# The cached YADE install (setup/build_yade.sh prints it; --check fails instead of building).
yade_install = $(shell setup/build_yade.sh --check 2>/dev/null | tail -n 1)

.PHONY: help setup deps yade plugin test test-kernel bench bench-shear clean
help:
	@echo "make setup        install Debian packages, build YADE once per machine (cached), build the plugin"
	@echo "make test         C++ kernel tests and the physics tests in YADE (pytest)"
	@echo "make plugin       rebuild the plugin only (never rebuilds YADE)"
	@echo "make bench        our contact law against YADE's stock linear law, same packing"
	@echo "make bench-shear  plane shear throughput (disk-steps/s), 1 and 2 threads, n = 1000 and 4000"
	@echo "make clean        remove build/ (the YADE cache stays)"

setup: deps yade plugin

deps:
	bash setup/install_deps.sh

yade: deps
	bash setup/build_yade.sh > /dev/null

plugin:
	@install=$(yade_install); [ -n "$$install" ] || { echo "no YADE build cached: run 'make setup'"; exit 1; }; \
	build=$$(dirname $$install)/build; libdir=$$(dirname $$(find $$install -name libyade.so -print -quit)); \
	$(MAKE) --no-print-directory -C cohesive_law YADE_BUILD=$$build YADE_LIBDIR=$$libdir OUT=$(CURDIR)/$(BUILD)/plugin \
	  && { [ "$$(cat $(PREFIX)/.install 2>/dev/null)" = "$$install" ] || bash setup/make_prefix.sh $$install $(PLUGIN) $(PREFIX); }

$(BUILD)/kernel_tests: tests/kernel/test_kernel.cpp cohesive_law/cohesive_tensile_kernel.h
	mkdir -p $(BUILD)
	g++ -std=c++17 -O2 -Wall -Wextra -Werror -Icohesive_law $< -lgtest -lgtest_main -pthread -o $@

test-kernel: $(BUILD)/kernel_tests
	$(BUILD)/kernel_tests

test: plugin $(BUILD)/kernel_tests
	$(PYTHON) -m pytest -q tests

bench: plugin
	bin/yade -j 1 -n -x bench/law_vs_stock.py

clean:
	rm -rf $(BUILD)

# Plane shear throughput, 1 and 2 threads, n = 1000 and 4000, interleaved.
bench-shear: plugin
	@for rep in 1 2 3; do for n in 1000 4000; do for j in 1 2; do \
	  bin/yade -j $$j -n -x bench/shear_throughput.py $$n 2>/dev/null | grep RESULT; done; done; done
