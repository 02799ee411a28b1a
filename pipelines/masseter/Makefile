# SPDX-License-Identifier: GPL-3.0-or-later
# The masseter static-bite study (Sect. 2.3.3-2.3.4): both masseters, seven motor-unit territory
# distributions plus the spatially constant status quo, one ramp-hold-ramp activity, a rigid
# mandible held at the right molar and both condyles; bite force, MUNI, MUTA, d_c, figures; and
# the maximal bite (every unit tetanic) beside the submaximal ones.
#
#   make -j2                      the whole study (distributions in parallel)
#   make report                   out/report.md: the table and the figures
#   make SMALL=1 OUT=/tmp/m       reduced size (coarse mesh, ~250 scaffolds, 10 ms samples)
#   make STUDY=my.json            another distribution table (see config/study.json)
#   make MASSETER=config/masseter-dynjaw-lines.json OUT=out-lines   the dynjaw-line geometry
#   make convergence              distribution 1 and the status quo at 3, 2 and 1.5 mm cells
BIN ?= ../../build/bin
# Figures are written to a unique temporary and renamed (scripts/atomic_out.sh).
ATOMIC ?= ../../scripts/atomic_out.sh
OUT ?= out
SMALL ?= 0
# SEED: the MUNI windows of metrics territory (innervation seeds are per distribution in STUDY)
SEED ?= 1
STUDY ?= config/study.json
# MASSETER: the geometry config (config/masseter-dynjaw-lines.json: both heads on the dynjaw lines)
MASSETER ?= config/masseter.json
PYTHON ?= python3
GNUPLOT ?= gnuplot

.DELETE_ON_ERROR:
.SECONDARY:
.PHONY: all report figures convergence clean

DISTS := $(shell $(PYTHON) scripts/configs.py list $(STUDY))
FIRST := $(firstword $(DISTS))
SIDES := left right
# CELL: hex edge of both masseters [m] (empty: config/masseter.json's 3 mm; SMALL: 6 mm).
CELL ?=
ifeq ($(SMALL),1)
  MESH_FLAGS := --cell-size $(or $(CELL),0.006)
  FE ?= config/fe-small.json
  ACTIVITY ?= config/activity-small.json
else
  MESH_FLAGS := $(if $(CELL),--cell-size $(CELL))
  FE ?= config/fe.json
  ACTIVITY ?= config/activity.json
endif
Q := --quiet

all: $(OUT)/summary.csv $(OUT)/summary.md figures

# The size mode is an input of everything: switching SMALL rebuilds instead of mixing sizes.
# Written while the Makefile is read, and only when it changes, so `make -q` stays exact.
MODE := SMALL=$(SMALL) CELL=$(CELL)
$(shell mkdir -p $(OUT) && { [ "$$(cat $(OUT)/mode.txt 2>/dev/null)" = "$(MODE)" ] || echo "$(MODE)" > $(OUT)/mode.txt; })

$(OUT) $(OUT)/config $(OUT)/fig $(addprefix $(OUT)/,$(DISTS) const max):
	mkdir -p $@

# --- geometry, shared by every distribution --------------------------------------------------
$(OUT)/mesh-%.h5: $(MASSETER) $(OUT)/mode.txt | $(OUT)
	$(BIN)/mesh masseter --config $< --side $* $(MESH_FLAGS) $(Q) -o $@

$(OUT)/config/fibre-track-%.json: $(STUDY) scripts/configs.py $(OUT)/mode.txt | $(OUT)/config
	$(PYTHON) scripts/configs.py fibre-track $(STUDY) $* $(SMALL) $@

$(OUT)/scaffolds-%.h5: $(OUT)/mesh-%.h5 $(OUT)/config/fibre-track-%.json
	$(BIN)/fibre-track $< --config $(OUT)/config/fibre-track-$*.json $(Q) -o $@

# --- activity: identical for every distribution ----------------------------------------------
$(OUT)/activity.h5: $(ACTIVITY) $(OUT)/mode.txt
	$(BIN)/mu-activity --config $(ACTIVITY) --csv $(OUT)/activity.csv $(Q) -o $@

# The status quo: sum_i w_i alpha_i(t), w_i the volume shares of the first distribution (right masseter).
$(OUT)/const/activity.h5: $(OUT)/activity.h5 $(OUT)/$(FIRST)/kappa-right.h5 | $(OUT)/const
	$(BIN)/mu-activity constant --activity $< --kappa $(OUT)/$(FIRST)/kappa-right.h5 $(Q) -o $@

# The maximal bite: every unit tetanic (alpha = 1) at the drive's peak, on the same time course.
$(OUT)/max/activity.h5: $(OUT)/activity.h5 | $(OUT)/max
	$(BIN)/mu-activity constant --activity $< --tetanic $(Q) -o $@

# --- per distribution and side ---------------------------------------------------------------
define side_rules
$(OUT)/%/innervate-$(1).json: $(STUDY) scripts/configs.py
	@mkdir -p $$(@D)
	$(PYTHON) scripts/configs.py innervate $(STUDY) $$* $(1) $$@

$(OUT)/%/innervation-$(1).h5: $(OUT)/scaffolds-$(1).h5 $(OUT)/%/innervate-$(1).json
	$(BIN)/innervate $$< --config $(OUT)/$$*/innervate-$(1).json --seed $$$$($(PYTHON) scripts/configs.py seed $(STUDY) $$*) $(Q) -o $$@

$(OUT)/%/kappa-$(1).h5: $(OUT)/mesh-$(1).h5 $(OUT)/scaffolds-$(1).h5 $(OUT)/%/innervation-$(1).h5
	$(BIN)/homogenise $$^ $(Q) -o $$@

$(OUT)/%/result-$(1).h5: $(OUT)/mesh-$(1).h5 $(OUT)/%/kappa-$(1).h5 $(OUT)/activity.h5 $(FE) config/bc.json config/material.json
	$(BIN)/fe-solve --mesh $(OUT)/mesh-$(1).h5 --kappa $(OUT)/$$*/kappa-$(1).h5 --activity $(OUT)/activity.h5 \
	  --material config/material.json --bc config/bc.json --config $(FE) $(Q) -o $$@

# One activity for the whole muscle: the status quo (const) and the maximal bite (max).
$(OUT)/const/result-$(1).h5 $(OUT)/max/result-$(1).h5: $(OUT)/%/result-$(1).h5: $(OUT)/mesh-$(1).h5 $(OUT)/%/activity.h5 $(FE) config/bc.json config/material.json
	$(BIN)/fe-solve --mesh $(OUT)/mesh-$(1).h5 --activity $(OUT)/$$*/activity.h5 \
	  --material config/material.json --bc config/bc.json --config $(FE) $(Q) -o $$@
endef
$(foreach s,$(SIDES),$(eval $(call side_rules,$(s))))

# Bite force under the config's support model (bite.csv) and every model's peak (bite.json).
$(OUT)/%/bite.csv $(OUT)/%/bite.json: $(OUT)/%/result-left.h5 $(OUT)/%/result-right.h5 config/bite.json
	$(BIN)/metrics bite --left $(OUT)/$*/result-left.h5 --right $(OUT)/$*/result-right.h5 --config config/bite.json \
	  --summary $(OUT)/$*/bite.json $(Q) -o $(OUT)/$*/bite.csv

# Territory metrics of the right masseter (Sect. 2.3.4), recruited = active at any time.
$(OUT)/%/territory.json $(OUT)/%/fibres.csv: $(OUT)/scaffolds-right.h5 $(OUT)/%/innervation-right.h5 $(OUT)/activity.h5 config/territory.json
	$(BIN)/metrics territory $(OUT)/scaffolds-right.h5 $(OUT)/$*/innervation-right.h5 --activity $(OUT)/activity.h5 \
	  --config config/territory.json --seed $(SEED) --fibres-csv $(OUT)/$*/fibres.csv $(Q) -o $(OUT)/$*/territory.json

# Activation alpha_m at the right masseter's seeds at the kept step nearest peak bite force
# (the status quo on distribution 1's seeds).
$(OUT)/%/activation.csv: $(OUT)/%/result-right.h5 $(OUT)/%/bite.json $(OUT)/$(FIRST)/fibres.csv scripts/section.py
	$(PYTHON) scripts/section.py $(OUT)/$*/result-right.pvd $(OUT)/$*/bite.json $(OUT)/$(FIRST)/fibres.csv $@

# --- tables, figures, report -----------------------------------------------------------------
RUNS := $(DISTS) const
$(OUT)/summary.csv $(OUT)/summary.md $(OUT)/overlap.csv $(OUT)/overlap.md &: $(foreach d,$(DISTS),$(OUT)/$(d)/bite.json $(OUT)/$(d)/territory.json) \
    $(OUT)/const/bite.json $(OUT)/max/bite.json scripts/summary.py $(STUDY)
	$(PYTHON) scripts/summary.py $(STUDY) $(OUT)

FIGS := $(foreach d,$(DISTS),$(OUT)/fig/territory-$(d).png) $(OUT)/fig/bite-force.png $(OUT)/fig/activation.png
figures: $(FIGS)

$(OUT)/fig/territory-%.png: $(OUT)/%/fibres.csv scripts/territory.gp | $(OUT)/fig
	$(ATOMIC) $@ $(GNUPLOT) -e "in='$<'; out='@TMP@'; title='distribution $*'" scripts/territory.gp

$(OUT)/fig/bite-force.png: $(foreach r,$(RUNS),$(OUT)/$(r)/bite.csv) scripts/bite.gp | $(OUT)/fig
	$(ATOMIC) $@ $(GNUPLOT) -e "dir='$(OUT)'; runs='$(DISTS)'; out='@TMP@'" scripts/bite.gp

$(OUT)/fig/activation.png: $(foreach r,$(RUNS),$(OUT)/$(r)/activation.csv) scripts/activation.gp | $(OUT)/fig
	$(ATOMIC) $@ $(GNUPLOT) -e "dir='$(OUT)'; runs='$(RUNS)'; out='@TMP@'" scripts/activation.gp

report: $(OUT)/report.md
$(OUT)/report.md: $(OUT)/summary.md $(FIGS) $(OUT)/$(FIRST)/bite.json scripts/report.py
	$(PYTHON) scripts/report.py $(STUDY) $(OUT) $(DISTS)

# Mesh convergence of distribution 1 and the status quo (bite force and angle at the peak):
# the default 3 mm and CONV_CELLS finer, each a sub-study in $(OUT)/conv-<cell>/.
CONV_CELLS ?= 0.003 0.002 0.0015
CONV_STUDY := $(OUT)/config/study-first.json
$(CONV_STUDY): $(STUDY) scripts/configs.py | $(OUT)/config
	$(PYTHON) scripts/configs.py first $(STUDY) $@
convergence: $(OUT)/convergence.md
$(OUT)/convergence.md: $(foreach c,$(CONV_CELLS),$(OUT)/conv-$(c)/$(FIRST)/bite.json $(OUT)/conv-$(c)/const/bite.json) scripts/convergence.py
	$(PYTHON) scripts/convergence.py $(OUT) $(FIRST) $(CONV_CELLS)
$(OUT)/conv-%/$(FIRST)/bite.json $(OUT)/conv-%/const/bite.json &: $(CONV_STUDY) $(BIN)/fe-solve
	$(MAKE) --no-print-directory OUT=$(OUT)/conv-$* CELL=$* SMALL=$(SMALL) STUDY=$(CONV_STUDY) \
	  $(OUT)/conv-$*/$(FIRST)/bite.json $(OUT)/conv-$*/const/bite.json

clean:
	rm -rf $(OUT)
