# The preset on a Slurm cluster (included by the Makefile with preset.mk; docs/cluster.md):
#   make -C pipeline slurm PRESET=paper SLURM_OPTS="--partition=cpu --account=lab --time=12:00:00"
# submits, with sbatch, the compress seeds (a job array) and the annealing chain (one job), then
# one job array with a task per measurement run (afterok on the anneal), then the merge of the
# shards (afterok on every run) and the analysis + figures + report (afterok on the merge).
# Every task writes its own shard database under $(SLURM_RESULTS)/$(PRESET)/shards (docs/cluster.md says
# where and why); re-running `make slurm` submits only what is unfinished.
SLURM_OPTS          ?=
SLURM_CPUS_ANNEAL   ?= 1
SLURM_CPUS_TAP      ?= 1
SLURM_CPUS_COMPRESS ?= 1
SLURM_CPUS_MERGE    ?= 1
SLURM_CPUS_REPORT   ?= 2
# Where shards, logs, the merged database and the report go (a folder every node sees).
SLURM_RESULTS       ?= $(RESULTS)/slurm
# Set to 1 to submit without building the tools first (the tools must exist in BUILD).
SLURM_NO_BUILD      ?=

SLURM_GAMMAS := $(shell printf '%s\n' $(GAMMAS) | sort -g -r)

.PHONY: slurm
slurm: $(if $(SLURM_NO_BUILD),,tools)
	@env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL -u MAKEOVERRIDES \
	  GN_PRESET='$(PRESET)' GN_PIPELINE='$(CURDIR)' GN_BUILD='$(BUILD)' \
	  GN_SLURM_RESULTS='$(SLURM_RESULTS)' GN_SLURM_OPTS='$(SLURM_OPTS)' \
	  GN_CPUS_ANNEAL='$(SLURM_CPUS_ANNEAL)' GN_CPUS_TAP='$(SLURM_CPUS_TAP)' \
	  GN_CPUS_COMPRESS='$(SLURM_CPUS_COMPRESS)' GN_CPUS_MERGE='$(SLURM_CPUS_MERGE)' \
	  GN_CPUS_REPORT='$(SLURM_CPUS_REPORT)' \
	  GN_ANNEAL='$(ANNEAL)' GN_GAMMAS='$(SLURM_GAMMAS)' GN_TAPS='$(TAPS)' \
	  GN_TAPSIM_ARGS='$(TAPSIM_ARGS)' GN_PROGRESS_EVERY='$(PROGRESS_EVERY)' \
	  GN_COMPRESS_SEEDS='$(if $(COMPRESS_STAMP),$(COMPRESS_SEEDS))' \
	  GN_COMPRESS_ARGS='--n $(COMPRESS_N) --phi $(COMPRESS_PHIS) --mode $(COMPRESS_MODE) $(COMPRESS_OPTS)' \
	  GN_ANNEAL_STAMPS='$(notdir $(ANNEAL_STAMPS))' GN_TAP_STAMPS='$(notdir $(TAP_STAMPS))' \
	  GN_COMPRESS_STAMPS='$(notdir $(COMPRESS_STAMP))' \
	  GN_SWEEP_ARGS="$$(printf '%q ' 'GAMMAS=$(GAMMAS)' 'ANNEAL=$(ANNEAL)' 'TAPS=$(TAPS)' \
	    'DISCARD=$(DISCARD)' 'N=$(N)' 'SEED=$(SEED)' 'NU=$(NU)' 'TAPSIM_OPTS=$(TAPSIM_OPTS)' \
	    'COMPRESS_N=$(COMPRESS_N)' 'COMPRESS_SEEDS=$(COMPRESS_SEEDS)' \
	    'COMPRESS_PHIS=$(COMPRESS_PHIS)' 'COMPRESS_MODE=$(COMPRESS_MODE)' \
	    'COMPRESS_OPTS=$(COMPRESS_OPTS)' 'FIG2_GAMMA=$(FIG2_GAMMA)')" \
	  $(CURDIR)/slurm/submit.sh
