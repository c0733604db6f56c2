# Sweep parameters of every preset, in one place. The Makefile uses <preset>_<NAME>; a NAME given
# on the command line overrides it: make -C pipeline quick GAMMAS="2 4 8" TAPS=60 DISCARD=20
#
# Protocol (docs/pipeline.md): an annealing chain of tapsim runs, ANNEAL = Gamma:taps stages
# from the highest Gamma down, the first from a random deposit (seed SEED), each next one from
# the last snapshot of the one before (tapsim --init-run). Every Gamma of GAMMAS is then one
# measurement run of TAPS taps from the anneal's last packing; the first DISCARD taps of each are
# the transient. One compress run (COMPRESS_N grains) per seed of COMPRESS_SEEDS stores the
# packings at COMPRESS_PHIS; Figs. 5 and 6 pool the packings of equal phi over the seeds.
# NU is tapsim's --nu; empty (every preset) is tapsim's default, 0.25: the paper's nu read as
# an angular frequency (docs/model.md). NU=1.5707963267948966 reads it literally.
# TAPSIM_OPTS / COMPRESS_OPTS are extra options for every tapsim / compress run. The compressed
# reference has mu = 0.1 (docs/studies/compressed-force-network/): it jams at phi_J = 0.828
# (N = 512, seeds 1-3), between the paper's 0.82 (unjammed) and 0.85 (jammed), and at 0.85 its
# force network falls apart closer to f* = 1 and more sharply, and its P(f_n) has a clearer
# maximum, than the frictionless one's (phi_J = 0.840, 0.85 only 0.01 above it); with mu = 0.5
# it jams at 0.80, below both. COMPRESS_MODE continuous takes the snapshots on the fly during the
# slow compression, so the unjammed one has the transient forces whose P(f_n) the paper shows
# (relaxed, it has none).

# quick: the README's first command (minutes on 2 cores).
quick_GAMMAS        := 1 2 4 6 10 16
quick_ANNEAL        := 16:5 10:5 6:5 4:10 2:5
quick_TAPS          := 45
quick_DISCARD       := 15
quick_N             := 512
quick_SEED          := 1
quick_TAPSIM_OPTS   :=
quick_COMPRESS_N    := 512
quick_COMPRESS_SEEDS := 1 2 3
quick_COMPRESS_PHIS := 0.82,0.85
quick_COMPRESS_MODE := continuous
quick_COMPRESS_OPTS := --mu 0.1
quick_FIG2_GAMMA    := 4

# paper: the paper's protocol, 500 taps discarded + 500 kept per Gamma, dense near the minimum.
paper_GAMMAS        := 0.5 1 1.5 2 2.5 3 3.5 4 4.5 5 5.5 6 7 8 10 13 16 20 25 30
paper_ANNEAL        := 30:20 16:20 10:20 6:20 4:20 2:20
paper_TAPS          := 1000
paper_DISCARD       := 500
paper_N             := 512
paper_SEED          := 1
paper_TAPSIM_OPTS   :=
paper_COMPRESS_N    := 512
paper_COMPRESS_SEEDS := 1 2 3 4 5
paper_COMPRESS_PHIS := 0.82,0.85
paper_COMPRESS_MODE := continuous
paper_COMPRESS_OPTS := --mu 0.1
paper_FIG2_GAMMA    := 4

# tiny: the CTest check of the whole chain (seconds): 48 grains in a 6.39 d wide box.
tiny_GAMMAS         := 2 8
tiny_ANNEAL         := 8:2 2:2
tiny_TAPS           := 4
tiny_DISCARD        := 1
tiny_N              := 48
tiny_SEED           := 1
tiny_TAPSIM_OPTS    := --width 6.39
tiny_COMPRESS_N     := 64
tiny_COMPRESS_SEEDS  := 1 2
tiny_COMPRESS_PHIS  := 0.82,0.85
tiny_COMPRESS_MODE  := continuous
tiny_COMPRESS_OPTS  := --mu 0.1
tiny_FIG2_GAMMA     := 2
