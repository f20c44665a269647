# Set-up, tests and benchmarks. `make help` lists the targets.
SHELL := /bin/bash
PYTHON := /usr/bin/python3.11
BUILD := build
PLUGIN := $(BUILD)/plugin/libcohesive_law.so
PREFIX := $(BUILD)/prefix

# The cached YADE install (setup/build_yade.sh prints it; --check fails instead of building).
yade_install = $(shell setup/build_yade.sh --check 2>/dev/null | tail -n 1)

.PHONY: help setup deps cluster-deps yade plugin test test-all test-kernel bench bench-shear bench-deps hooke-vs-lammps bench-lammps bench-n bench-incline stability accuracy-cost time-to-answer clean
help:
	@echo "make setup        install Debian packages, build YADE once per machine (cached), build the plugin"
	@echo "make test         the fast tier: kernel tests, every contact-law identity, lean path, shear cell, incline stress balance, resume, bad input (minutes)"
	@echo "make test-all     every test, the long ones too (CI)"
	@echo "make plugin       rebuild the plugin only (never rebuilds YADE)"
	@echo "make bench        our contact law against YADE's stock linear law, same packing"
	@echo "make bench-shear  plane shear throughput (disk-steps/s), lean path and stock engines (1 and 2 threads), n = 1000 and 4000"
	@echo "make bench-lammps the same cell in our YADE scene and in LAMMPS (pair granular and gran/hooke/history, and our engine with its gran/hooke/history: the ratio on identical physics), in turn, one core each, n = 1000, 4000, 16 000: results/throughput_vs_lammps.csv (make bench-deps first)"
	@echo "make bench-n      disk-steps/s against n = 250 ... 64000, every engine (results/throughput_vs_n.{csv,png})"
	@echo "make shear        plane-shear campaign over ETA x I (N, STRAIN, TRANSIENT, SHEAR_OPTS); make -j 2 runs two at once"
	@echo "make incline      steady incline runs at INCLINE=\"Bo:theta ...\" (H, LENGTH, KAPPA_INCLINE, DURATION, TRANSIENT_TIME)"
	@echo "make ramps        incline ramps lowering the slope from RAMP=\"Bo:theta ...\" until the flow stops (RAMP_RATE)"
	@echo "make law          fits mu*(I) = mu_s* + b I and nu(I) = nu_max - a I per eta: RESULTS/law.json, law.csv"
	@echo "make figures      the paper's Fig. 2 and 3 and nu, z against I, in RESULTS/figures (PNG and PDF)"
	@echo "make report       RESULTS/report.md: the law, how it was obtained, the figures (runs what is missing)"
	@echo "make outputs      the law, figures and report remade from the runs present in RESULTS, starting none"
	@echo "make campaign     every run of the campaign (shear, incline, ramps), then the law, figures and report (make -j 2; hours)"
	@echo "make campaign-runs the runs alone, incline and shear in turn (what a long background campaign runs)"
	@echo "make check-vars   check every campaign variable (and *_OPTS) before anything runs"
	@echo "make collect      finished runs of RESULTS copied into PUBLISH (summaries, coarsened series, no states) to commit"
	@echo "make cluster-deps Debian's SLURM and munge (LAUNCH=slurm campaigns, setup/local_slurm.sh)"
	@echo "make bench-deps   LAMMPS from its wheel, for make bench-lammps, bench-n, hooke-vs-lammps and test-all"
	@echo "make hooke-vs-lammps  steady mu* and nu of LAMMPS's gran/hooke/history in LAMMPS and through our seam: results/hooke_vs_lammps.json"
	@echo "make shear-table  the shear campaign as a yade-batch table"
	@echo "make snapshots    RUN=<run dir> [OUT=dir FRAMES=K]: its state's picture (disks, contact network), VTK for ParaView, space-time map, movie"
	@echo "make status       each run under RESULTS: finished, failed, running (by which process), or stopped where it can be continued"
	@echo "make quick        all of the above, small and short (minutes), in runs/quick"
	@echo "                  defaults: RESULTS=$(RESULTS) ETA=\"$(ETA)\" I=\"$(I)\" N=$(N) STRAIN=$(STRAIN) TRANSIENT=$(TRANSIENT)"
	@echo "make bench-incline the incline's step (gravity, fixed base, layer stresses): flowing-disk-steps/s, 3 repeats"
	@echo "make stability    time step and controller gp sweeps of plane shear: where runs fail (results/stability.*)"
	@echo "make time-to-answer time steps to mu* +- TARGET (0.005) at I = 0.05, eta = 30, fresh packing against warm start (results/time_to_answer_*.json)"
	@echo "make accuracy-cost one setting at a time (dt, kappa, n, Verlet distance, averaging strain): error against CPU time (results/accuracy_cost*)"
	@echo "make clean        remove build/ (the YADE cache stays)"

setup: deps yade plugin

deps:
	bash setup/install_deps.sh

# Debian's SLURM and munge, for campaigns through SLURM on this machine (setup/local_slurm.sh) and their test
cluster-deps:
	bash setup/install_deps.sh slurm-wlm munge

yade: deps
	bash setup/build_yade.sh > /dev/null

plugin:
	@install=$(yade_install); [ -n "$$install" ] || { echo "no YADE build cached: run 'make setup'"; exit 1; }; \
	build=$$(dirname $$install)/build; libdir=$$(dirname $$(find $$install -name libyade.so -print -quit)); \
	$(MAKE) --no-print-directory -C plugin YADE_BUILD=$$build YADE_LIBDIR=$$libdir OUT=$(CURDIR)/$(BUILD)/plugin PLUGIN_FLAGS='$(PLUGIN_FLAGS)' \
	  && { [ "$$(cat $(PREFIX)/.install 2>/dev/null)" = "$$install $$(sha256sum setup/make_prefix.sh | cut -c1-12)" ] \
	       || bash setup/make_prefix.sh $$install $(PLUGIN) $(PREFIX); }

$(BUILD)/kernel_tests: $(wildcard tests/kernel/*.cpp) $(wildcard plugin/*/*_kernel.h)
	mkdir -p $(BUILD)
	g++ -std=c++17 -O2 -Wall -Wextra -Werror -Iplugin/laws -Iplugin/lean -Iplugin/scene $(wildcard tests/kernel/*.cpp) -lgtest -lgtest_main -pthread -o $@

test-kernel: $(BUILD)/kernel_tests
	$(BUILD)/kernel_tests

# two tiers, two processes (pytest-xdist; a file's tests stay on one worker, so its fixtures run once):
# make test leaves out the tests marked slow (minutes); make test-all runs everything (CI)
PYTEST := $(PYTHON) -m pytest -q -n 2 --dist loadfile
test: plugin $(BUILD)/kernel_tests
	$(PYTEST) -m "not slow and not lammps" tests

# where the benchmarks' steady cells are kept (bench/dense_lattice.py reads the same variable)
BENCH_CELLS ?= $(HOME)/.cache/cohesive-flows/bench_cells
export BENCH_CELLS

# (the LAMMPS tests: its wheel, and the 1000-disk bench cell whose state they start from)
test-all: plugin $(BUILD)/kernel_tests bench-deps $(BENCH_CELLS)/cell_n1000.json
	$(PYTEST) tests

bench: plugin
	bin/yade -j 1 -n -x bench/law_vs_stock.py

clean:
	rm -rf $(BUILD)


# where the time step and the controller's gp make plane shear fail: results/stability.csv and .png
stability: plugin
	$(PYTHON) bench/stability.py results runs/stability

# accuracy against cost: the sweeps run two at a time (resumable, runs/accuracy_cost), then charts and tables
accuracy-cost: plugin
	$(PYTHON) bench/accuracy_cost_sweep.py runs/accuracy_cost 2
	$(PYTHON) -m analysis.accuracy_cost runs/accuracy_cost results

# mu* +- TARGET at I = 0.05, eta = 30: a fresh packing against a warm start from the sweep's I = 0.1 state
TARGET ?= 0.005
time-to-answer: plugin
	@[ -f runs/accuracy_cost/I0.1_eta30/base/summary.json ] || { echo "run 'make accuracy-cost' first (the warm start's source)"; exit 1; }
	$(PYTHON) bench/time_to_answer.py runs/accuracy_cost/I0.1_eta30/base runs/time_to_answer results $(TARGET)


# Plane shear throughput, 1 and 2 threads, n = 1000 and 4000, interleaved.
# (the lean path is serial; YADE's stock engines run on OpenMP threads: one run per core is the campaigns' way)
bench-shear: plugin $(BENCH_CELLS)/cell_n1000.json $(BENCH_CELLS)/cell_n4000.json
	@for rep in 1 2 3; do for n in 1000 4000; do \
	  OMP_NUM_THREADS=1 bin/yade -j 1 -n -x bench/shear_throughput.py $$n 2>/dev/null | grep RESULT; \
	  for j in 1 2; do OMP_NUM_THREADS=$$j bin/yade -j $$j -n -x bench/shear_throughput.py $$n 5000 stock 2>/dev/null | grep RESULT; done; \
	done; done

# LAMMPS (PyPI wheel, GRANULAR package, with the wheel's MPICH) for the throughput comparison, outside the checkout
BENCH_VENV ?= $(HOME)/.cache/cohesive-flows/bench-venv
# (its own numpy, no system packages: Debian's mpi4py, which python3-vtk9 brings, is built for another MPI and makes the
# wheel abort at start, "Invalid communicator"; a venv made earlier with the system's packages is made anew)
bench-deps:
	if grep -qs 'include-system-site-packages = true' $(BENCH_VENV)/pyvenv.cfg; then rm -rf $(BENCH_VENV); fi
	[ -x $(BENCH_VENV)/bin/python ] || $(PYTHON) -m venv $(BENCH_VENV)
	$(BENCH_VENV)/bin/pip install -q "lammps[mpi]==2025.7.22.2.0" "numpy==2.4.6"

# both engines start from the same steady sheared cell, made once by our scene (3 strain units), kept outside the
# checkout (BENCH_CELLS, above)
$(BENCH_CELLS)/cell_n%.json: | plugin
	OMP_NUM_THREADS=1 bin/yade -j 1 -n -x bench/prepare_cell.py $* 3 2>&1 | grep RESULT

# steady plane shear with LAMMPS's gran/hooke/history in LAMMPS and through our seam, mu* and nu at two I (~10 min)
hooke-vs-lammps: plugin bench-deps $(BENCH_CELLS)/cell_n1000.json
	BENCH_VENV=$(BENCH_VENV) $(PYTHON) bench/steady_vs_lammps.py --out results/hooke_vs_lammps.json

bench-lammps: plugin $(BENCH_CELLS)/cell_n1000.json $(BENCH_CELLS)/cell_n4000.json $(BENCH_CELLS)/cell_n16000.json
	BENCH_VENV=$(BENCH_VENV) $(PYTHON) bench/vs_lammps.py --n 1000 4000 16000 --repeats 5 --csv results/throughput_vs_lammps.csv

# instructions per disk-step by part of the lean step, counted by valgrind's callgrind (repeatable on a loaded host);
# LL=size,assoc,line simulates that cache as the last level (e.g. a core's L2: 524288,8,64)
BENCH_N ?= 1000
# the incline's step: flowing-disk-steps per second from a flowing state of the campaign's incline (Bo = 50, 25 deg),
# made once (40 time units) and kept with the cells
INCLINE_STATE := $(BENCH_CELLS)/incline_Bo50_theta25_H30_L40/state.yade.gz
$(INCLINE_STATE): | plugin
	set -o pipefail; OMP_NUM_THREADS=1 bin/yade -j 1 -n -x yade_scripts/incline.py theta=25 Bo=50 H=30 L=40 kappa=1e4 duration=40 \
	  transient=0 state_every=0 out=$(dir $@) 2>&1 | tail -n 1
bench-incline: plugin $(INCLINE_STATE)
	@for rep in 1 2 3; do OMP_NUM_THREADS=1 bin/yade -j 1 -n -x bench/incline_throughput.py 2>/dev/null | grep RESULT; done


# disk-steps per second against n (250 ... 64 000) for ours, YADE stock and both LAMMPS styles, with its figure
bench-n: plugin
	BENCH_VENV=$(BENCH_VENV) $(PYTHON) bench/throughput_vs_n.py --csv results/throughput_vs_n.csv

# ---- campaigns -----------------------------------------------------------------------------------
# Each run is its output directory; its summary.json (written last, atomically) is the file target,
# so `make -j 2 shear` runs points in parallel, an interrupted campaign resumes (an unfinished run
# continues from its last checkpoint) and a finished run is never recomputed. A run's directory name
# holds every setting that differs between runs, so changed inputs are new targets.
RESULTS ?= runs/campaign
# (refused here, before make splits it into targets: empty, the runs would go to /; a space, two targets)
$(if $(strip $(RESULTS)),,$(error ERROR: RESULTS is empty: it must name the campaign's directory (default runs/campaign)))
$(if $(word 2,$(RESULTS)),$(error ERROR: RESULTS = '$(RESULTS)' holds a space, which make cannot take in a path: choose one without))
# Committed runs (summary, parameters, coarsened series; no states) that stand for finished runs of the same
# directory under RESULTS: a missing run found there is restored, not recomputed. REUSE= recomputes all.
REUSE ?= results/campaign
# Plane shear: each point KAPPA:ETA:I runs until mu* is known to +-max(TOL_ABS, TOL_REL |mu*|) (the adaptive
# stop, over the steady window the data give, at least TRANSIENT strain discarded), or STRAIN, or MAX_STEPS.
N ?= 1000
STRAIN ?= 2000
TRANSIENT ?= 1
TOL_REL ?= 0.02
TOL_ABS ?= 0.005
MAX_STEPS ?= 30000000
# the adaptive stop averages over at least MIN_WINDOW strain units (and 8 independent samples): common/steady.py
MIN_WINDOW ?= 10
# points stiffer than COMPRESS_ABOVE are compressed at COMPRESS_KAPPA, then stiffened (compress_kappa): at kappa = 1e6
# that took 0.23 M steps of preparation instead of 6.9 M, and mu* within its errors (results/campaign.md)
COMPRESS_ABOVE ?= 3e6
COMPRESS_KAPPA ?= 1e5
compress_arg = $(shell awk 'BEGIN { if ($(1) > $(COMPRESS_ABOVE)) print "compress_kappa=$(COMPRESS_KAPPA)" }')
SHEAR_OPTS ?=
# the campaign's points, kappa:eta:I, written once in campaign/grid.py (with why each block is there)
grid = $(foreach k,$(1),$(foreach e,$(2),$(foreach i,$(3),$(k):$(e):$(i))))
CAMPAIGN_POINTS := $(shell $(PYTHON) -m campaign.grid)
# `make shear ETA="0 30" I="0.05 0.1" KAPPA=1e5` runs that grid instead (what is not given: the paper's values)
ETA ?=
I ?=
KAPPA ?=
SHEAR_POINTS ?= $(if $(strip $(ETA)$(I)$(KAPPA)),$(call grid,$(or $(KAPPA),1e4),$(or $(ETA),0 10 30 50 70),$(or $(I),0.01 0.025 0.05 0.1 0.2 0.3)),$(CAMPAIGN_POINTS))
empty :=
space := $(empty) $(empty)
opts_tag = $(if $(strip $(1)),_$(subst =,,$(subst $(space),_,$(strip $(1)))))
# REPLICAS=k: k seeds per point, run side by side, each to the target error times sqrt(k) (the analysis
# combines them: the wall time to an answer falls as cores are added)
REPLICAS ?= 1
replica_tol = $(shell awk 'BEGIN { print $(1) * sqrt($(REPLICAS)) }')
SHEAR_DIR := $(RESULTS)/shear_n$(N)_rel$(TOL_REL)_abs$(TOL_ABS)_max$(STRAIN)_steps$(MAX_STEPS)_from$(TRANSIENT)_win$(MIN_WINDOW)$(if $(filter-out 1,$(REPLICAS)),_rep$(REPLICAS))$(call opts_tag,$(SHEAR_OPTS))
point_word = $(word $(2),$(subst :, ,$(1)))
replica_tags := $(if $(filter-out 1,$(REPLICAS)),$(addprefix _s,$(shell seq 2 $(REPLICAS))))
SHEAR_RUNS := $(foreach p,$(SHEAR_POINTS),$(foreach r,_s1 $(replica_tags),$(SHEAR_DIR)/k$(call point_word,$(p),1)/I$(call point_word,$(p),3)_eta$(call point_word,$(p),2)$(filter-out _s1,$(r))/summary.json))

# incline: steady runs at Bo:theta pairs, ramps lowering the slope from Bo:theta. kappa = kn/P_base = 1e4 as the
# shear cell's kn/P (at 1e3 a Bo 200 layer deposits as a static block). Slopes measured at H = 30, kappa = 1e4:
# Bo 200 steady at 32 deg (accelerates at 34-40), Bo 100 accelerates at 32 (+6 %); at kappa = 1e3 Bo 0, 50 were
# steady at 21, 27 deg, and kappa = 1e4 grains are the less cohesive: the ramps start at or just above those.
INCLINE ?= 0:21 50:25 100:28 200:32
RAMP ?= 0:22 50:26 100:30 200:32
H ?= 30
LENGTH ?= 40
KAPPA_INCLINE ?= 1e4
DURATION ?= 600
TRANSIENT_TIME ?= 300
RAMP_RATE ?= 0.02 0.01
RAMP_TRANSIENT ?= 100
INCLINE_OPTS ?=
INCLINE_DIR := $(RESULTS)/incline_H$(H)_L$(LENGTH)_k$(KAPPA_INCLINE)$(call opts_tag,$(INCLINE_OPTS))
pair_dir = Bo$(word 1,$(subst :, ,$(1)))_theta$(word 2,$(subst :, ,$(1)))
INCLINE_RUNS := $(foreach p,$(INCLINE),$(INCLINE_DIR)/steady_$(call pair_dir,$(p))_t$(DURATION)_from$(TRANSIENT_TIME)/summary.json)
RAMP_RUNS := $(foreach r,$(RAMP_RATE),$(foreach p,$(RAMP),$(INCLINE_DIR)/ramp_$(call pair_dir,$(p))_rate$(r)_from$(RAMP_TRANSIENT)/summary.json))
ALL_RUNS := $(SHEAR_RUNS) $(INCLINE_RUNS) $(RAMP_RUNS)
progress = @$(PYTHON) -m campaign.progress --just $@ $(RESULTS) $(1)

.PHONY: shear incline ramps runs law figures report outputs campaign campaign-runs quick shear-table collect status bad-input-table
failures = @$(PYTHON) -m campaign.progress --fail-if-failed $(RESULTS) $(1)
shear: $(SHEAR_RUNS)
	$(call failures,$(SHEAR_RUNS))
incline: $(INCLINE_RUNS)
	$(call failures,$(INCLINE_RUNS))
ramps: $(RAMP_RUNS)
	$(call failures,$(RAMP_RUNS))
runs: $(ALL_RUNS)
	$(call failures,$(ALL_RUNS))

# ---- where a run goes: a core of this machine, or a SLURM job of its own (LAUNCH=slurm; make -j N bounds the
# jobs in flight). SLURM_OPTS: sbatch's other options (--partition, --account, --qos); SLURM_MEM per job.
LAUNCH ?= local
SLURM_OPTS ?=
SLURM_MEM ?= 2G
export SLURM_MEM SLURM_OPTS
# time limits: a plane-shear point's from its step cap at 2.5e6 disk-steps per second (a loaded core, measured
# 2.5-6.5e6), plus 10 minutes of preparation; an incline run's a day (a job that times out continues when resubmitted)
SLURM_TIME_SHEAR ?= $(if $(filter 0,$(MAX_STEPS)),1-00:00:00,$(shell awk 'BEGIN { print int($(MAX_STEPS) * $(N) / 2.5e6 / 60) + 10 }'))
SLURM_TIME_INCLINE ?= 1-00:00:00
# $(1) job name, $(2) its time limit (sbatch --time), $(3) the command; the run's log is $(@D).log either way
launch = $(if $(filter slurm,$(LAUNCH)),bash setup/slurm_run.sh $(@D) $(1) $(2) -- $(3),$(3) >> $(@D).log 2>&1)

# every variable that reaches a run, checked by the scenes' own rules before any run starts
CHECKED_VARS := N STRAIN TRANSIENT TOL_REL TOL_ABS MAX_STEPS MIN_WINDOW COMPRESS_ABOVE COMPRESS_KAPPA SHEAR_OPTS SHEAR_POINTS ETA I KAPPA H LENGTH KAPPA_INCLINE \
  DURATION TRANSIENT_TIME RAMP_RATE RAMP_TRANSIENT INCLINE RAMP INCLINE_OPTS REPLICAS LAUNCH RESULTS
.PHONY: check-vars
check-vars:
	@$(PYTHON) yade_scripts/check_campaign.py $(foreach v,$(CHECKED_VARS),'$(v)=$($(v))')

# a run found in REUSE (the same path below RESULTS) is copied, not run; fails when there is none
reused = rel=$(patsubst $(RESULTS)/%,%,$(@D)); [ -n "$(REUSE)" ] && [ -f "$(REUSE)/$$rel/$(1)" ]
copy_reused = mkdir -p $(@D) && cp -r "$(REUSE)/$$rel/." $(@D)/
restored = $(call reused,summary.json) && $(copy_reused) && echo "restored $(@D) from $(REUSE)"
# (a retried point's old failed.json goes first: the one after the run is then this run's)
started = mkdir -p $(@D); rm -f $(@D)/failed.json; [ -e $(RESULTS)/.started ] || date +%s > $(RESULTS)/.started
# A run that blew up (it leaves failed.json) is a point done, and failed: its recipe succeeds, so that the law and the
# report are made from the other points and list it; any other error fails the target. A point that failed before,
# here or in REUSE, is not run again unless RETRY_FAILED=1. The targets shear, incline, ramps, runs and campaign end
# with the count of failed points, and fail when there is one.
RETRY_FAILED ?=
failed = { echo "run failed: $(@D) (log: $(@D).log)"; tail -n 5 $(@D).log; [ -f $(@D)/failed.json ]; }
known_failure = [ -z "$(RETRY_FAILED)" ] && { [ -f $(@D)/failed.json ] || { $(call reused,failed.json) && $(copy_reused); }; } \
  && echo "known failure, not run again: $(@D) (RETRY_FAILED=1 runs it again)"

# $* = k<kappa>/I<I>_eta<eta>[_s<seed>]
shear_point = $(subst _, ,$(lastword $(subst /, ,$(1))))
shear_kappa = $(patsubst k%,%,$(firstword $(subst /, ,$(1))))
shear_I = $(patsubst I%,%,$(word 1,$(call shear_point,$(1))))
shear_eta = $(patsubst eta%,%,$(word 2,$(call shear_point,$(1))))
shear_seed = $(if $(word 3,$(call shear_point,$(1))),seed=$(patsubst s%,%,$(word 3,$(call shear_point,$(1)))))
shear_args = I=$(call shear_I,$*) eta=$(call shear_eta,$*) kappa=$(call shear_kappa,$*) $(call shear_seed,$*) n=$(N) \
  strain=$(STRAIN) transient_strain=$(TRANSIENT) target_rel_error=$(call replica_tol,$(TOL_REL)) \
  target_error=$(call replica_tol,$(TOL_ABS)) min_window_strain=$(MIN_WINDOW) max_steps=$(MAX_STEPS) \
  $(call compress_arg,$(call shear_kappa,$*)) $(SHEAR_OPTS) out=$(@D)
$(SHEAR_DIR)/%/summary.json: | plugin check-vars
	@{ $(restored); } || { $(known_failure); } || { $(started); echo "bin/yade -n -x yade_scripts/plane_shear.py $(shear_args)"; \
	  $(call launch,cf-shear-$(subst /,-,$*),$(SLURM_TIME_SHEAR),OMP_NUM_THREADS=1 bin/yade -j 1 -n -x yade_scripts/plane_shear.py $(shear_args)) \
	  || $(failed); }
	$(call progress,$(SHEAR_RUNS))

incline_args = $(subst _theta, theta=,$(patsubst Bo%,Bo=%,$*)) H=$(H) L=$(LENGTH) kappa=$(KAPPA_INCLINE)
$(INCLINE_DIR)/steady_%_t$(DURATION)_from$(TRANSIENT_TIME)/summary.json: | plugin check-vars
	@{ $(restored); } || { $(known_failure); } || { $(started); echo "bin/yade -n -x yade_scripts/incline.py $(incline_args) duration=$(DURATION) ..."; \
	  $(call launch,cf-incline-$*,$(SLURM_TIME_INCLINE),OMP_NUM_THREADS=1 bin/yade -j 1 -n -x yade_scripts/incline.py \
	    $(incline_args) duration=$(DURATION) transient=$(TRANSIENT_TIME) $(INCLINE_OPTS) out=$(@D)) || $(failed); }
	$(call progress,$(INCLINE_RUNS))

# $* = Bo<Bo>_theta<theta>_rate<rate>
ramp_args = $(subst _theta, theta=,$(patsubst Bo%,Bo=%,$(firstword $(subst _rate, ,$*)))) H=$(H) L=$(LENGTH) \
  kappa=$(KAPPA_INCLINE) ramp_rate=$(lastword $(subst _rate, ,$*))
$(INCLINE_DIR)/ramp_%_from$(RAMP_TRANSIENT)/summary.json: | plugin check-vars
	@{ $(restored); } || { $(known_failure); } || { $(started); echo "bin/yade -n -x yade_scripts/incline.py protocol=ramp $(ramp_args) ..."; \
	  $(call launch,cf-ramp-$*,$(SLURM_TIME_INCLINE),OMP_NUM_THREADS=1 bin/yade -j 1 -n -x yade_scripts/incline.py \
	    protocol=ramp $(ramp_args) transient=$(RAMP_TRANSIENT) duration=1e5 $(INCLINE_OPTS) out=$(@D)) || $(failed); }
	$(call progress,$(RAMP_RUNS))

# the same shear runs as a yade-batch table: bin/yade-batch -j 2 <table> yade_scripts/plane_shear.py
shear-table:
	@mkdir -p $(SHEAR_DIR)
	@{ echo "I eta kappa n strain transient_strain target_rel_error target_error max_steps $(foreach o,$(SHEAR_OPTS),$(word 1,$(subst =, ,$(o)))) out"; \
	  $(foreach p,$(SHEAR_POINTS),echo "$(call point_word,$(p),3) $(call point_word,$(p),2) $(call point_word,$(p),1) $(N) $(STRAIN) $(TRANSIENT) $(TOL_REL) $(TOL_ABS) $(MAX_STEPS) $(foreach o,$(SHEAR_OPTS),$(word 2,$(subst =, ,$(o)))) $(SHEAR_DIR)/k$(call point_word,$(p),1)/I$(call point_word,$(p),3)_eta$(call point_word,$(p),2)";) \
	} > $(SHEAR_DIR)/campaign.table; echo $(SHEAR_DIR)/campaign.table

# analysis: the law table, the figures, the report; each remade when a run it reads is newer
# the linear law is fitted up to LAW_I_MAX: above I ~ 0.2 mu* bends below the line (measured, eta = 0)
LAW_I_MAX ?= 0.2
# the analysis recipes, once: the targets below remake them when a run is newer; `outputs` remakes them from the runs
# present, starting none (a committed tree such as results/campaign with points still missing)
define law_recipe
	$(PYTHON) -m analysis.law $(SHEAR_DIR) --out $(RESULTS)/law.json --csv $(RESULTS)/law.csv --points $(RESULTS)/points.csv --I-max $(LAW_I_MAX)
endef
define figures_recipe
	$(PYTHON) -m analysis.collapse $(SHEAR_DIR) --out $(RESULTS)/collapse.json --figure $(RESULTS)/figures
	$(PYTHON) -m analysis.figures --shear $(SHEAR_DIR) --incline $(INCLINE_DIR) --out $(RESULTS)/figures --I-max $(LAW_I_MAX) \
	  --law $(RESULTS)/law.json --collapse $(RESULTS)/collapse.json --points $(RESULTS)/points.csv
	$(PYTHON) -m analysis.incline_prediction --law $(RESULTS)/law.json --incline $(INCLINE_DIR) --out $(RESULTS)/incline_prediction.json --figure $(RESULTS)/figures
	$(PYTHON) -m analysis.snapshots bands $(SHEAR_DIR) $(RESULTS)/figures
	$(PYTHON) -m analysis.rigid_limit $(RESULTS)/points.csv --law $(RESULTS)/law.json --out $(RESULTS)/rigid_limit.json --figure $(RESULTS)/figures
	touch $(RESULTS)/figures/.done
endef
define report_recipe
	$(PYTHON) -m analysis.report --results $(RESULTS) --shear $(SHEAR_DIR) --incline $(INCLINE_DIR) --out $(RESULTS)/report.md --I-max $(LAW_I_MAX) \
	  --grid "$(SHEAR_POINTS)"
endef

$(RESULTS)/law.json: $(SHEAR_RUNS)
	$(law_recipe)

$(RESULTS)/figures/.done: $(RESULTS)/law.json $(INCLINE_RUNS) $(RAMP_RUNS)
	$(figures_recipe)

$(RESULTS)/report.md: $(RESULTS)/figures/.done
	$(report_recipe)

outputs:
	$(law_recipe)
	$(figures_recipe)
	$(report_recipe)

law: $(RESULTS)/law.json
figures: $(RESULTS)/figures/.done
report: $(RESULTS)/report.md
campaign: report
	$(call failures,$(ALL_RUNS))
# the runs alone (what a long background campaign runs; the analysis then reads them or their collected copy),
# incline and shear runs taken in turn, so that with -j 2 one core goes to each until the inclines are done
interleave = $(subst @, ,$(join $(addsuffix @,$(1)),$(2)))
campaign-runs: $(call interleave,$(RAMP_RUNS) $(INCLINE_RUNS),$(SHEAR_RUNS))

# what each run under RESULTS is doing now (a run holds its directory's lock while it lives)
status:
	@$(PYTHON) -m campaign.status $(RESULTS)

# finished runs of RESULTS copied into PUBLISH (summaries, coarsened gzipped series; never states) to commit
PUBLISH ?= results/campaign
collect:
	$(PYTHON) -m campaign.collect $(RESULTS) $(PUBLISH)

# pictures of one run: its last state (disks, contact network; VTK files for ParaView), its space-time map of the local
# shear rate and, with FRAMES=K, a movie of K frames every EVERY steps from its state: in OUT (default RUN/pictures)
RUN ?=
OUT ?= $(RUN)/pictures
FRAMES ?= 0
EVERY ?= 200
.PHONY: snapshots
snapshots: plugin
	@[ -n "$(RUN)" ] && [ -d "$(RUN)" ] || { echo "ERROR: make snapshots: RUN = '$(RUN)' must be a run directory (RUN=runs/...)"; exit 2; }
	OMP_NUM_THREADS=1 bin/yade -j 1 -n -x yade_scripts/export_state.py $(RUN) $(OUT) frames=$(FRAMES) every=$(EVERY) 2>&1 | grep -E 'RESULT|ERROR'
	$(PYTHON) -m analysis.snapshots state $(OUT) $(OUT)/state.png
	$(PYTHON) -m analysis.snapshots spacetime $(RUN) $(OUT)/spacetime.png
	@if [ "$(FRAMES)" != 0 ]; then $(PYTHON) -m analysis.snapshots movie $(OUT) $(OUT)/movie.mp4; fi

# docs/bad_inputs.md: every bad input of tests/test_bad_input.py and what it gets
bad-input-table: plugin
	WRITE_BAD_INPUT_TABLE=1 $(PYTHON) -m pytest -q tests/test_bad_input.py

# everything end to end in a few minutes (what `make test` exercises)
QUICK := N=200 ETA="0 30" I="0.05 0.1 0.2" STRAIN=5 TRANSIENT=1 REUSE= \
  INCLINE="0:21 20:32" RAMP="0:21" H=10 LENGTH=20 KAPPA_INCLINE=1e3 DURATION=120 TRANSIENT_TIME=60 RAMP_TRANSIENT=30 RAMP_RATE="0.2 0.1"
QUICK_RESULTS ?= runs/quick
quick:
	$(MAKE) --no-print-directory report $(QUICK) RESULTS=$(QUICK_RESULTS)
