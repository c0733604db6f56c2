# granular-networks pipeline: setup, build, test, and the presets that chain the tools.
#   make -C pipeline quick    # set up, build, run the quick preset -> results/quick/report.html
#   make -C pipeline paper    # the paper's protocol (hours; interrupt and re-run to continue)
#   make -C pipeline test     # set up, build, run every test
# Sweep parameters: presets.mk (override on the command line: make -C pipeline quick GAMMAS="2 4").
# The rules of one preset are in preset.mk; `make -C pipeline PRESET=quick report` runs them with
# tools already built (what the CTest check does; CMake never runs a preset).
SHELL       := /bin/bash
.SHELLFLAGS := -o pipefail -ec
ROOT       := $(abspath $(CURDIR)/..)
BUILD      ?= $(ROOT)/build
ASAN_BUILD ?= $(ROOT)/build-asan
RESULTS    ?= $(ROOT)/results
JOBS       ?= 2
TAPSIM     := $(BUILD)/apps/tapsim/tapsim
NETAN      := $(BUILD)/apps/netan/netan
COMPRESS   := $(BUILD)/apps/compress/compress
TOOL_TARGETS := tapsim netan compress

.PHONY: all setup configure build tools test test-sanitize quick paper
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
	cmake --build $(BUILD) -j $(JOBS) --target $(TOOL_TARGETS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The same suite under AddressSanitizer + UndefinedBehaviorSanitizer, at -O2 -g1 (line tables are
# what the sanitizers need for file:line reports) and the test files at -O1 (cmake/GnTargets.cmake):
# compiling the instrumented test files is most of what this target costs, and -O1 compiles them
# about 2.5 times faster (48 s against 122 s for netan_cli_test.cpp at -O2 -g1), while the libraries
# and tools at -O2 keep the simulations the tests run fast.
test-sanitize: setup
	cmake -S $(ROOT) -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGN_SANITIZE=ON \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS)

# A preset: set up, build the tools, then run its rules with JOBS independent runs at a time.
quick paper: tools
	@start=$$(date +%s); \
	$(MAKE) --no-print-directory -j $(JOBS) PRESET=$@ report; \
	echo "$@: done in $$(( $$(date +%s) - start )) s"

ifneq ($(PRESET),)
include $(CURDIR)/preset.mk
include $(CURDIR)/slurm.mk
endif
