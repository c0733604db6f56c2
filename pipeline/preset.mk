# The rules of one preset (included by the Makefile when PRESET is set), from runs to report:
#
#   runs/*.run        one stamp per tapsim/compress run, holding its run id (the database is the
#                     real cache: a finished run with the same parameters and model identity is
#                     not redone, an unfinished one resumes, so interrupting and re-running make
#                     continues; a tool of another model makes a new run, or stops with exit 2
#                     at an unfinished run of the old one)
#   analysis.stamp    netan analyze over the database (a no-op for analysed snapshots)
#   labels.stamp      netan label: the sweep (SWEEP) and role of every run, and the transient
#                     (the first DISCARD taps) of each measurement run
#   data/*.csv        netan summary and the SQL of sql/ over the sweep's runs (by their labels),
#                     all reading the state views of schemas/views.sql (state_statistics)
#   figures/*.svg|png gnuplot scripts of plots/, Fig. 2 from netan render
#   report.html       report.py
#
# Every target depends on exactly what it is made from; data/sweep.key holds the parameters that
# are not in a file name (SWEEP, DISCARD, FIG2_GAMMA, the run list), rewritten only when they
# change; ids/* the identity of the code of each tool (below), likewise.
include $(CURDIR)/presets.mk
ifeq ($(filter $(PRESET),quick paper tiny),)
$(error PRESET = '$(PRESET)': not a preset of presets.mk (quick, paper, tiny))
endif

# The preset's parameters; a variable given on the command line wins over these.
GAMMAS        := $($(PRESET)_GAMMAS)
ANNEAL        := $($(PRESET)_ANNEAL)
TAPS          := $($(PRESET)_TAPS)
DISCARD       := $($(PRESET)_DISCARD)
N             := $($(PRESET)_N)
SEED          := $($(PRESET)_SEED)
NU            := $($(PRESET)_NU)
TAPSIM_OPTS   := $($(PRESET)_TAPSIM_OPTS)
COMPRESS_N    := $($(PRESET)_COMPRESS_N)
COMPRESS_SEEDS := $($(PRESET)_COMPRESS_SEEDS)
COMPRESS_PHIS := $($(PRESET)_COMPRESS_PHIS)
COMPRESS_MODE := $($(PRESET)_COMPRESS_MODE)
COMPRESS_OPTS := $($(PRESET)_COMPRESS_OPTS)
FIG2_GAMMA    := $($(PRESET)_FIG2_GAMMA)
# The sweep's name in the database (sweep_runs.sweep; netan summary --sweep, the SQL, the report).
SWEEP         := $(PRESET)
PROGRESS_EVERY ?= 30

OUT  := $(RESULTS)/$(PRESET)
DB   := $(OUT)/results.db
RUNS := $(OUT)/runs
DATA := $(OUT)/data
FIG  := $(OUT)/figures
PY   := python3

.PHONY: report runs analyze data figures results-page
.DELETE_ON_ERROR:

# ---- the code ----------------------------------------------------------------------------------
# ids/tapsim and ids/compress: the model identity their runs record, ids/netan the analysis
# identity of its analyses (each tool's --identity; docs/ARCHITECTURE.md, "Provenance"), read at
# every make and rewritten only when it changes. A stamp depends on the identity of the tool
# that makes it, not on the binary: a rebuilt tool of another identity makes its runs or its
# analysis again (beside the old ones), one of the same identity (a comment changed, a rebuild)
# makes nothing.
IDS := $(OUT)/ids
read_identity = $(shell mkdir -p $(IDS); id=$$($(2) --identity 2>/dev/null) && test -n "$$id" && \
  { test "$$(cat $(IDS)/$(1) 2>/dev/null)" = "$$id" || printf '%s\n' "$$id" > $(IDS)/$(1); })
$(call read_identity,tapsim,$(TAPSIM))$(call read_identity,compress,$(COMPRESS))$(call read_identity,netan,$(NETAN))
$(IDS)/%:
	@echo "no identity of $* ($(BUILD) has no working $*): make -C pipeline tools" >&2; exit 1

# ---- runs ---------------------------------------------------------------------------------------
hash = $(shell printf '%s' '$(1)' | md5sum | cut -c1-10)
TAPSIM_ARGS := --n $(N) --seed $(SEED) $(if $(NU),--nu $(NU)) $(TAPSIM_OPTS)

# $(call run_tool,LABEL,COMMAND): one tapsim or compress run into the database; the stamp ($@)
# gets the run id, which the tool prints alone on stdout. Messages go to stderr, labelled.
define run_tool
@mkdir -p $(RUNS)
$(2) --progress-every $(PROGRESS_EVERY) 2>&1 >$@.tmp | sed -u 's/^/  [$(1)] /'
@test -s $@.tmp && mv $@.tmp $@
endef
# $(call run_tapsim,GAMMA,TAPS,EXTRA ARGS)
run_tapsim = $(call run_tool,Gamma $(1),$(TAPSIM) --db $(DB) --gamma $(1) --taps $(2) $(TAPSIM_ARGS) $(3))

# The annealing chain: stage k = word k of ANNEAL (GAMMA:TAPS), from the deposit (k = 1) or
# from the last snapshot of stage k - 1. A stage's name encodes every stage up to it.
ANNEAL_K      := $(words $(ANNEAL))
stage_gamma    = $(word 1,$(subst :, ,$(word $(1),$(ANNEAL))))
stage_taps     = $(word 2,$(subst :, ,$(word $(1),$(ANNEAL))))
stage_stamp    = $(RUNS)/anneal$(1)-g$(call stage_gamma,$(1))-t$(call stage_taps,$(1))-$(call hash,$(TAPSIM_ARGS) $(wordlist 1,$(1),$(ANNEAL))).run
STAGES        := $(if $(ANNEAL),$(shell seq 1 $(ANNEAL_K)))
ANNEAL_STAMPS := $(foreach k,$(STAGES),$(call stage_stamp,$(k)))
ANNEAL_LAST   := $(lastword $(ANNEAL_STAMPS))

define anneal_rule
$(call stage_stamp,$(1)): $(if $(filter 1,$(1)),,$(call stage_stamp,$(shell expr $(1) - 1))) $(IDS)/tapsim | $(TAPSIM)
	$$(call run_tapsim,$(call stage_gamma,$(1)),$(call stage_taps,$(1)),$(if $(filter 1,$(1)),,--init-run $$$$(cat $$<)))
endef
$(foreach k,$(STAGES),$(eval $(call anneal_rule,$(k))))

# Measurement runs: one per Gamma, each from the anneal's last packing (or a deposit if ANNEAL
# is empty).
MEASURE_TAG := t$(TAPS)-$(call hash,$(TAPSIM_ARGS) $(ANNEAL))
# Highest Gamma first: those taps are the slowest, so make -j starts them first.
TAP_STAMPS  := $(foreach g,$(shell printf '%s\n' $(GAMMAS) | sort -g -r),$(RUNS)/tap-g$(g)-$(MEASURE_TAG).run)
$(RUNS)/tap-g%-$(MEASURE_TAG).run: $(ANNEAL_LAST) $(IDS)/tapsim | $(TAPSIM)
	$(call run_tapsim,$*,$(TAPS),$(if $(ANNEAL_LAST),--init-run $$(cat $<)))

# One compress run (periodic box, no gravity) per seed of COMPRESS_SEEDS, each with a snapshot
# at each of COMPRESS_PHIS; its packings of one phi pool into one state over the seeds.
comma := ,
compress_stamp = $(RUNS)/compress-n$(COMPRESS_N)-$(call hash,$(subst $(comma),_,$(COMPRESS_PHIS)) $(COMPRESS_MODE) $(1) $(COMPRESS_OPTS)).run
COMPRESS_STAMP := $(foreach s,$(COMPRESS_SEEDS),$(call compress_stamp,$(s)))
define compress_rule
$(call compress_stamp,$(1)): $(IDS)/compress | $(COMPRESS)
	$$(call run_tool,compress seed $(1),$$(COMPRESS) --db $$(DB) --n $$(COMPRESS_N) --phi $$(COMPRESS_PHIS) --mode $$(COMPRESS_MODE) --seed $(1) $$(COMPRESS_OPTS))
endef
$(foreach s,$(COMPRESS_SEEDS),$(eval $(call compress_rule,$(s))))

RUN_STAMPS := $(ANNEAL_STAMPS) $(TAP_STAMPS) $(COMPRESS_STAMP)
runs: $(RUN_STAMPS)

# ---- parameters that are in no file name ---------------------------------------------------------
SWEEP_KEY := preset=$(PRESET) sweep=$(SWEEP) discard=$(DISCARD) fig2_gamma=$(FIG2_GAMMA) runs=$(notdir $(RUN_STAMPS))
$(shell mkdir -p $(DATA); test "$$(cat $(DATA)/sweep.key 2>/dev/null)" = '$(SWEEP_KEY)' || printf '%s' '$(SWEEP_KEY)' > $(DATA)/sweep.key)
KEY := $(DATA)/sweep.key

# ---- analysis and data --------------------------------------------------------------------------
$(OUT)/analysis.stamp: $(RUN_STAMPS) $(IDS)/netan | $(NETAN)
	$(NETAN) analyze --db $(DB) --jobs $(JOBS) -q
	@touch $@
analyze: $(OUT)/analysis.stamp

# Every run of this sweep labelled with its role (netan label --replace: the runs of an earlier
# parameter set lose theirs): the anneal stages in chain order, the measurement runs with their
# transient (the first DISCARD taps) and the compressed references. The SQL selects through it.
LABEL = $(NETAN) label --db $(DB) --sweep '$(SWEEP)' --replace
$(OUT)/labels.stamp: $(RUN_STAMPS) $(KEY) | $(NETAN)
	$(LABEL) --role anneal --stage 1 $(if $(ANNEAL_STAMPS),--run $(foreach f,$(ANNEAL_STAMPS),$$(cat $(f))))
	$(LABEL) --role measurement --discard $(DISCARD) $(if $(TAP_STAMPS),--run $(foreach f,$(TAP_STAMPS),$$(cat $(f))))
	$(LABEL) --role reference $(if $(COMPRESS_STAMP),--run $(foreach f,$(COMPRESS_STAMP),$$(cat $(f))))
	@touch $@
STATES_READY := $(OUT)/analysis.stamp $(OUT)/labels.stamp

# Every state of the database with its mean and 95% CI (netan summary; the same numbers as the
# sweep's tapped.csv and compressed.csv, which the SQL below selects from the same view).
$(DATA)/summary_all.csv: $(STATES_READY)
	$(NETAN) summary --db $(DB) --csv > $@

# The SQL of sql/ on the database (read-only), the sweep's name in temp table cfg. Several run
# at once under make -j: the busy timeout makes one wait while another opens the WAL.
SQLITE = sqlite3 -batch -readonly -csv -header -cmd ".timeout 10000" \
  -cmd "CREATE TEMP TABLE cfg AS SELECT $(FIG2_GAMMA) AS fig2_gamma, '$(SWEEP)' AS sweep" \
  -cmd ".read $(CURDIR)/sql/states.sql" $(DB)
SQL_DATA := tapped compressed force_networks force_histograms polygon_forces phi_per_tap fig2_snapshot
$(DATA)/%.csv: $(CURDIR)/sql/%.sql $(CURDIR)/sql/states.sql $(STATES_READY) $(KEY)
	$(SQLITE) < $< > $@

DATA_FILES := $(DATA)/summary_all.csv $(foreach d,$(SQL_DATA),$(DATA)/$(d).csv)
data: $(DATA_FILES)

# ---- figures ------------------------------------------------------------------------------------
PLOTS := fig1_phi fig3_network fig4_polygons fig5_force_networks fig6_force_distribution \
         fig7_polygon_forces sigma_trace transient
FIGURE_FILES := $(foreach p,$(PLOTS) fig2_contacts fig2_forces,$(FIG)/$(p).svg $(FIG)/$(p).png)

$(FIG)/%.svg $(FIG)/%.png: $(CURDIR)/plots/%.gp $(CURDIR)/plots/style.gp
	@mkdir -p $(FIG)
	for fmt in svg png; do \
	  gnuplot -e "data='$(DATA)'; out='$(FIG)/$*'; fmt='$$fmt'" $(CURDIR)/plots/style.gp $<; done
$(foreach p,fig1_phi fig3_network fig4_polygons sigma_trace,$(FIG)/$(p).svg): $(DATA)/tapped.csv
$(FIG)/fig5_force_networks.svg: $(DATA)/force_networks.csv
$(FIG)/fig6_force_distribution.svg: $(DATA)/force_histograms.csv
$(FIG)/fig7_polygon_forces.svg: $(DATA)/polygon_forces.csv
$(FIG)/transient.svg: $(DATA)/phi_per_tap.csv $(KEY)

# Fig. 2: the last snapshot of the tapped run nearest FIG2_GAMMA, its contact network and the
# force network at the paper's f* = 0.4.
$(FIG)/fig2_contacts.svg $(FIG)/fig2_contacts.png $(FIG)/fig2_forces.svg $(FIG)/fig2_forces.png &: \
    $(DATA)/fig2_snapshot.csv | $(NETAN)
	@mkdir -p $(FIG)
	$(NETAN) render --db $(DB) --snapshot $$(sed -n 2p $<) -o $(FIG)/fig2_contacts.svg
	$(NETAN) render --db $(DB) --snapshot $$(sed -n 2p $<) --fstar 0.4 -o $(FIG)/fig2_forces.svg
	rsvg-convert -w 600 $(FIG)/fig2_contacts.svg -o $(FIG)/fig2_contacts.png
	rsvg-convert -w 600 $(FIG)/fig2_forces.svg -o $(FIG)/fig2_forces.png

figures: $(FIGURE_FILES)

# ---- report -------------------------------------------------------------------------------------
$(OUT)/report.html: $(CURDIR)/report.py $(CURDIR)/sql/states.sql $(FIGURE_FILES) $(DATA_FILES) \
    $(STATES_READY) $(KEY)
	$(PY) $(CURDIR)/report.py --preset $(PRESET) --db $(DB) --sweep '$(SWEEP)' \
	  --states-sql $(CURDIR)/sql/states.sql --figures $(FIG) -o $@
report: $(OUT)/report.html
	@echo "report: $(OUT)/report.html"

# ---- results page -------------------------------------------------------------------------------
# The scorecard, branch test, states, figures and data as a Markdown page (results_page.py); the
# paper preset's is committed: make -C pipeline PRESET=paper results-page PAGE=$PWD/docs/results
PAGE ?= $(OUT)/results-page
$(PAGE)/README.md: $(CURDIR)/results_page.py $(CURDIR)/report.py $(CURDIR)/sql/states.sql \
    $(FIGURE_FILES) $(DATA_FILES) $(STATES_READY) $(KEY)
	$(PY) $(CURDIR)/results_page.py --preset $(PRESET) --db $(DB) --sweep '$(SWEEP)' \
	  --states-sql $(CURDIR)/sql/states.sql --data $(DATA) --figures $(FIG) -o $(PAGE)
results-page: $(PAGE)/README.md

# make -s PRESET=quick print-GAMMAS: a parameter as the rules see it (tests, scripts).
print-%:
	@echo '$($*)'
