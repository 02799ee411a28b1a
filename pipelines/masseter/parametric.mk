# SPDX-License-Identifier: GPL-3.0-or-later
# MODEL=parametric (included by the Makefile): two box-shaped heads per side turned to dissection
# angles (mesh masseter, config/masseter.json), each side solved on its own with origin and
# insertion fixed, the bite force from a rigid mandible loaded by both insertion reactions
# (metrics bite, config/bite.json). Provides, per run of RUNS, what the Makefile's tables and
# figures read: <run>/bite.csv, <run>/bite.json, and per distribution territory.json, fibres.csv;
# CONST_KAPPA, whose volume shares make the status quo.
# MASSETER: the geometry config (config/masseter-dynjaw-lines.json: both heads on the dynjaw lines)
MASSETER ?= config/masseter.json
SIDES := left right
# CELL: hex edge of both masseters [m] (empty: config/masseter.json's 3 mm; SMALL: 6 mm).
CELL ?=
ifeq ($(SMALL),1)
  MESH_FLAGS := --cell-size $(or $(CELL),0.006)
  FE ?= config/fe-small.json
else
  MESH_FLAGS := $(if $(CELL),--cell-size $(CELL))
  FE ?= config/fe.json
endif
MODEL_MODE := CELL=$(CELL) MASSETER=$(MASSETER)
CONST_KAPPA := $(OUT)/$(FIRST)/kappa-right.h5

# --- geometry, shared by every distribution --------------------------------------------------
$(OUT)/mesh-%.h5: $(MASSETER) $(OUT)/mode.txt | $(OUT)
	$(BIN)/mesh masseter --config $< --side $* $(MESH_FLAGS) $(Q) -o $@

$(OUT)/config/fibre-track-%.json: $(STUDY) scripts/configs.py $(OUT)/mode.txt | $(OUT)/config
	$(PYTHON) scripts/configs.py fibre-track $(STUDY) $* $(SMALL) $@

$(OUT)/scaffolds-%.h5: $(OUT)/mesh-%.h5 $(OUT)/config/fibre-track-%.json
	$(BIN)/fibre-track $< --config $(OUT)/config/fibre-track-$*.json $(Q) -o $@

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

# Mesh convergence of distribution 1 and the status quo (bite force and angle at the peak):
# the default 3 mm and CONV_CELLS finer, each a sub-study in $(OUT)/conv-<cell>/.
.PHONY: convergence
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
