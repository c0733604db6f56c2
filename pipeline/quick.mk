# The quick preset: a reduced sweep over Gamma for CI and a first look (minutes on 2 cores).
# Override any of these on the command line: make -C pipeline quick GAMMAS="2 4 8" TAPS=20
GAMMAS  ?= 1 2 4 6 10 16
TAPS    ?= 30
DISCARD ?= 10
N       ?= 512
SEED    ?= 1
