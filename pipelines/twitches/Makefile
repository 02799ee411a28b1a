# SPDX-License-Identifier: GPL-3.0-or-later
# The motor-unit pool's twitches (mu-activity defaults, the masseter pool of Sect. 2.3.3): one
# discharge of every unit at t = 0, alpha_i(t) and the twitch force alpha_i IR_i at Eq. 9's nominal
# sizes (8 -> 53 fibres), calibrated amplitudes (default) beside every rate times one scaling.
#
#   make            out/calibrated.csv, out/uniform.csv, out/twitches.png, out/summary.txt
#   make figure     also copies the figure to docs/tools/twitches.png (committed)
#   make clean
BIN ?= ../../build/bin
ATOMIC ?= ../../scripts/atomic_out.sh
OUT ?= out
GNUPLOT ?= gnuplot
PYTHON ?= python3

.DELETE_ON_ERROR:
.PHONY: all figure clean

all: $(OUT)/twitches.png $(OUT)/summary.txt
	@cat $(OUT)/summary.txt
	@echo "twitches: figure $(OUT)/twitches.png"

figure: $(OUT)/twitches.png
	cp $< ../../docs/tools/twitches.png

$(OUT):
	mkdir -p $@

$(OUT)/%.h5 $(OUT)/%.csv: config/%.json | $(OUT)
	$(BIN)/mu-activity --config $< --csv $(OUT)/$*.csv --quiet -o $(OUT)/$*.h5

$(OUT)/summary.txt: $(OUT)/calibrated.csv $(OUT)/uniform.csv scripts/summary.py
	$(PYTHON) scripts/summary.py $(OUT)/calibrated.csv $(OUT)/uniform.csv > $@

$(OUT)/twitches.png: $(OUT)/calibrated.csv $(OUT)/uniform.csv scripts/twitches.gp
	$(ATOMIC) $@ $(GNUPLOT) -e "cal='$(OUT)/calibrated.csv'; uni='$(OUT)/uniform.csv'; out='@TMP@'" scripts/twitches.gp

clean:
	rm -rf $(OUT)
