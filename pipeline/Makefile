# granular-networks pipeline: setup, build, test, and the presets that chain the tools.
#   make -C pipeline quick   # set up, build, run the quick sweep into results/quick.db
#   make -C pipeline test    # set up, build, run every test
ROOT   := $(abspath $(CURDIR)/..)
BUILD  ?= $(ROOT)/build
ASAN_BUILD ?= $(ROOT)/build-asan
RESULTS ?= $(ROOT)/results
JOBS   ?= 2
TAPSIM := $(BUILD)/apps/tapsim/tapsim
NETAN  := $(BUILD)/apps/netan/netan

include $(CURDIR)/quick.mk

.PHONY: all setup configure build tools test test-sanitize quick quick-runs quick-analyze quick-summary clean-quick
all: quick

setup:
	$(ROOT)/scripts/setup-deps.sh

configure: setup
	cmake -S $(ROOT) -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DGN_BUILD_BENCHMARKS=ON

# Everything, tests included.
build: configure
	cmake --build $(BUILD) -j $(JOBS)

# Only the tools the presets run.
tools: configure
	cmake --build $(BUILD) -j $(JOBS) --target tapsim netan

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The same suite under AddressSanitizer + UndefinedBehaviorSanitizer.
test-sanitize: setup
	cmake -S $(ROOT) -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGN_SANITIZE=ON
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS)

# ---- quick preset -------------------------------------------------------------------------
QUICK_DB    := $(RESULTS)/quick.db
QUICK_STAMP := $(RESULTS)/quick-runs
# A stamp per run, named by its parameters, so changing TAPS, N or SEED starts new runs.
RUN_TAG     := taps$(TAPS)-n$(N)-seed$(SEED)
QUICK_RUNS  := $(foreach g,$(GAMMAS),$(QUICK_STAMP)/gamma$(g)-$(RUN_TAG).done)

quick: tools
	$(MAKE) -j $(JOBS) quick-runs
	$(MAKE) quick-analyze
	$(MAKE) quick-summary

quick-runs: $(QUICK_RUNS)

# One tapsim process per Gamma, all writing to one database; re-running resumes or skips.
$(QUICK_STAMP)/gamma%-$(RUN_TAG).done: $(TAPSIM)
	@mkdir -p $(QUICK_STAMP)
	$(TAPSIM) --db $(QUICK_DB) --gamma $* --taps $(TAPS) --n $(N) --seed $(SEED) --progress-every 20
	@touch $@

# Network metrics of every stored snapshot (a no-op for snapshots already analysed).
quick-analyze:
	$(NETAN) analyze --db $(QUICK_DB) --jobs $(JOBS)

quick-summary:
	@echo "Steady-state packing fraction per Gamma (first $(DISCARD) taps discarded), from $(QUICK_DB):"
	@sqlite3 -cmd ".parameter set @discard $(DISCARD)" $(QUICK_DB) < $(CURDIR)/phi_summary.sql
	@echo
	@$(NETAN) summary --db $(QUICK_DB) --discard $(DISCARD)
	@echo
	@echo "Results database: $(QUICK_DB) (query it with sqlite3; see README.md)"

clean-quick:
	rm -rf $(QUICK_STAMP) $(QUICK_DB) $(QUICK_DB)-wal $(QUICK_DB)-shm
