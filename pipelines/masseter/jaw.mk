# SPDX-License-Identifier: GPL-3.0-or-later
# The anatomical jaw (Sect. 2.3.3, Step 3): both BodyParts3D masseters (four heads) on the
# finite-element mandible with both lower first molars, in one solve: origins fixed, the right
# molar's occlusal nodes fixed (their reaction is the bite force), the condyles sliding without
# friction on the temporal bones' fossae. The maximal bite (every unit tetanic) over the
# method's ramp; per-head fibre angles. Standalone or included by the Makefile:
#
#   make -f jaw.mk                   out/jaw: mesh, fibres, angles.json, max/bite.csv, max/bite.json
#   make -f jaw.mk JAW_SIZE=0.005    another cell size [m] (config/jaw/mesh.json: 3 mm)
#   make JAW_MATERIAL=config/jaw/material-dynjaw.json   per-head S_max to dynjaw's forces (jaw.md)
#   make JAW_MATERIAL=config/jaw/material-dynjaw-scaled.json   dynjaw's forces, every muscle stress scaled (force-level.md)
#   make JAW_FIBRES=config/jaw/fibres-tendinous.json   2 mm tendinous attachments (force-level.md)
#   make JAW_MATERIAL=config/jaw/material.json JAW_FIBRES=config/jaw/fibres.json   the 0.447 MPa law, no tendon
#   make -f jaw.mk jaw-convergence   the maximal bite (alpha 1) and the fibre angles at 3, 2.5 and 2 mm
#   make JAW_SEEDING=method          the study seeded on the method's one section (jaw.md, "Seeding")
#   make rigid                       the rigid-mandible alternative on the jaw's own loads (out/rigid.md)
BIN ?= ../../build/bin
PYTHON ?= python3
JAW_CONFIG ?= config/jaw
JAW_ACTIVITY ?= config/activity-small.json
# The material: dynjaw's per-head force level, every muscle stress scaled (the default; README,
# "Force level"), or config/jaw/material.json (the parametric model's 0.447 MPa law).
JAW_MATERIAL_DEFAULT := $(JAW_CONFIG)/material-dynjaw-scaled.json
JAW_MATERIAL ?= $(JAW_MATERIAL_DEFAULT)
# The fibres: one Laplace potential per head with 0.5 mm tendinous rims at every attachment (the
# default), config/jaw/fibres.json without them, or fibres-tendinous.json with 2 mm (force-level.md).
JAW_FIBRES_DEFAULT := $(JAW_CONFIG)/fibres-tendon.json
JAW_FIBRES ?= $(JAW_FIBRES_DEFAULT)
# Included by the Makefile (MODEL=jaw; RUNS is the Makefile's): the study's folder, and its own
# time grid (config/jaw/fe-study*.json) on the study's activity.
ifdef RUNS
  JAW_OUT := $(OUT)
  ifeq ($(SMALL),1)
    JAW_SIZE ?= 0.008
    JAW_FE ?= $(JAW_CONFIG)/fe-study-small.json
  else
    JAW_SIZE ?=
    JAW_FE ?= $(JAW_CONFIG)/fe-study.json
  endif
else
  JAW_OUT ?= out/jaw
  JAW_SIZE ?=
  JAW_FE ?= $(JAW_CONFIG)/fe.json
endif
JAW_CONV_SIZES ?= 0.003 0.0025 0.002
JAW_DATA := $(wildcard data/*.stl)
JAW_Q := --quiet

.PHONY: jaw jaw-convergence jaw-clean jaw-defaults
jaw: $(JAW_OUT)/angles.json $(JAW_OUT)/max/bite.json

# $(1): output folder, $(2): --size flag (empty: the config's), $(3): fe-solve config
define jaw_rules
$(1)/mesh-surface.h5: $(JAW_CONFIG)/mesh.json $(JAW_DATA)
	mkdir -p $(1)
	$(BIN)/mesh from-surface --config $(JAW_CONFIG)/mesh.json $(2) --seed 1 $(JAW_Q) -o $$@
$(1)/mesh.h5: $(1)/mesh-surface.h5 $(JAW_FIBRES)
	$(BIN)/mesh fibres --laplace $$< --config $(JAW_FIBRES) $(JAW_Q) -o $$@
$(1)/angles.json: $(1)/mesh.h5
	$(BIN)/metrics fibre-angles --mesh $$< $(JAW_Q) -o $$@
$(1)/max/result.h5: $(1)/mesh.h5 $(JAW_OUT)/max/activity.h5 $(JAW_MATERIAL) $(JAW_CONFIG)/bc.json $(3)
	mkdir -p $(1)/max
	$(BIN)/fe-solve --mesh $$< --activity $(JAW_OUT)/max/activity.h5 --material $(JAW_MATERIAL) \
	  --bc $(JAW_CONFIG)/bc.json --config $(3) -q -o $$@
$(1)/max/bite.json: $(1)/max/result.h5
	$(BIN)/metrics bite --reactions $$< --set right_occlusal $(JAW_Q) --summary $$@ -o $(1)/max/bite.csv
endef

$(eval $(call jaw_rules,$(JAW_OUT),$(if $(JAW_SIZE),--size $(JAW_SIZE)),$(JAW_FE)))
# Convergence of the maximal bite to alpha 1 (config/jaw/fe.json) at each size of JAW_CONV_SIZES;
# JAW_CONV_FE=config/jaw/fe-convergence.json stops at alpha 0.6 (the ramp to 0.15 s), where the
# 0.447 MPa law without tendon still solves at 2.5 and 2 mm (force-level.md).
JAW_CONV_FE ?= $(JAW_CONFIG)/fe.json
$(foreach s,$(JAW_CONV_SIZES),$(eval $(call jaw_rules,$(JAW_OUT)/conv-$(s),--size $(s),$(JAW_CONV_FE))))

ifndef RUNS
# The method's ramp (0.25 s up, 0.1 s held, 0.25 s down; 10 ms samples) with every unit tetanic:
# alpha(t) = E(t) / max E, alpha 1 over the hold. No innervation is needed.
$(JAW_OUT)/activity.h5: $(JAW_ACTIVITY)
	mkdir -p $(JAW_OUT)
	$(BIN)/mu-activity --config $< $(JAW_Q) -o $@
$(JAW_OUT)/max/activity.h5: $(JAW_OUT)/activity.h5
	mkdir -p $(JAW_OUT)/max
	$(BIN)/mu-activity constant --activity $< --tetanic $(JAW_Q) -o $@
else
# --- the study (MODEL=jaw): what the Makefile's tables and figures read, per run of RUNS -------
# Seeds on the method's section (one horizontal plane at mid-height through both heads of each
# masseter), one motor-unit pool per masseter (unit i of both driven by alpha_i), one kappa for
# the whole jaw (homogenise --part), one solve per run, the bite from the molar's reaction.
# The seeding (jaw.md, "Seeding"): each head on its own mid-height section, the units laid out on
# the method's section (heads, the default), or the method's one section alone (method).
JAW_SEEDING ?= heads
ifeq ($(JAW_SEEDING),method)
  JAW_TRACK := -method
else ifeq ($(JAW_SEEDING),heads)
  JAW_TRACK :=
else
  $(error JAW_SEEDING=$(JAW_SEEDING): expected heads or method)
endif
MODEL_MODE := JAW_SIZE=$(JAW_SIZE)$(if $(filter-out $(JAW_MATERIAL_DEFAULT),$(JAW_MATERIAL)), JAW_MATERIAL=$(JAW_MATERIAL))$(if $(filter-out $(JAW_FIBRES_DEFAULT),$(JAW_FIBRES)), JAW_FIBRES=$(JAW_FIBRES))$(if $(filter-out heads,$(JAW_SEEDING)), JAW_SEEDING=$(JAW_SEEDING))
CONST_KAPPA := $(OUT)/$(FIRST)/kappa.h5
# Another size (SMALL, JAW_SIZE) in the same OUT meshes again.
$(OUT)/mesh-surface.h5: $(OUT)/mode.txt
JAW_PARTS = --part left_superficial,left_deep $(OUT)/scaffolds-left.h5 $(OUT)/$*/innervation-left.h5 \
  --part right_superficial,right_deep $(OUT)/scaffolds-right.h5 $(OUT)/$*/innervation-right.h5

$(OUT)/scaffolds-%.h5: $(OUT)/mesh.h5 $(JAW_CONFIG)/fibre-track$(JAW_TRACK)-%.json
	$(BIN)/fibre-track $< --config $(JAW_CONFIG)/fibre-track$(JAW_TRACK)-$*.json $(JAW_Q) -o $@

define jaw_side
$(OUT)/%/innervate-$(1).json: $(STUDY) $(JAW_CONFIG)/anchor.json scripts/configs.py
	@mkdir -p $$(@D)
	$(PYTHON) scripts/configs.py innervate-rule $(STUDY) $$* $(1) $(JAW_CONFIG)/anchor.json $$@
$(OUT)/%/innervation-$(1).h5: $(OUT)/scaffolds-$(1).h5 $(OUT)/%/innervate-$(1).json
	$(BIN)/innervate $$< --config $(OUT)/$$*/innervate-$(1).json --seed $$$$($(PYTHON) scripts/configs.py seed $(STUDY) $$*) $(JAW_Q) -o $$@
endef
$(foreach s,left right,$(eval $(call jaw_side,$(s))))

$(OUT)/%/kappa.h5: $(OUT)/mesh.h5 $(OUT)/scaffolds-left.h5 $(OUT)/scaffolds-right.h5 $(OUT)/%/innervation-left.h5 $(OUT)/%/innervation-right.h5
	$(BIN)/homogenise $< $(JAW_PARTS) $(JAW_Q) -o $@

JAW_SOLVE_IN := $(OUT)/mesh.h5 $(JAW_MATERIAL) $(JAW_CONFIG)/bc.json $(JAW_FE)
$(addprefix $(OUT)/,$(addsuffix /result.h5,$(DISTS))): $(OUT)/%/result.h5: $(OUT)/%/kappa.h5 $(OUT)/activity.h5 $(JAW_SOLVE_IN)
	$(BIN)/fe-solve --mesh $(OUT)/mesh.h5 --kappa $< --activity $(OUT)/activity.h5 --material $(JAW_MATERIAL) \
	  --bc $(JAW_CONFIG)/bc.json --config $(JAW_FE) -q -o $@
$(OUT)/const/result.h5: $(OUT)/const/activity.h5 $(JAW_SOLVE_IN)
	$(BIN)/fe-solve --mesh $(OUT)/mesh.h5 --activity $< --material $(JAW_MATERIAL) \
	  --bc $(JAW_CONFIG)/bc.json --config $(JAW_FE) -q -o $@

$(addprefix $(OUT)/,$(addsuffix /bite.json,$(DISTS) const)): $(OUT)/%/bite.json: $(OUT)/%/result.h5
	$(BIN)/metrics bite --reactions $< --set right_occlusal $(JAW_Q) --summary $@ -o $(OUT)/$*/bite.csv
$(addprefix $(OUT)/,$(addsuffix /bite.csv,$(DISTS) const max)): $(OUT)/%/bite.csv: $(OUT)/%/bite.json

# The rigid-mandible alternative on the jaw's own loads (make rigid; README, "Three models"): each
# masseter's pull on the mandible is the sum of its heads' origin reactions (its equilibrium), and
# metrics bite puts both on a rigid mandible held at the molar and on the eminence slopes.
JAW_RIGID := $(JAW_CONFIG)/bite-rigid.json
$(addprefix $(OUT)/,$(addsuffix /bite-rigid.json,$(RUNS))): $(OUT)/%/bite-rigid.json: $(OUT)/%/result.h5 $(JAW_RIGID)
	$(BIN)/metrics bite --left $< --right $< --left-set left_superficial_origin+left_deep_origin \
	  --right-set right_superficial_origin+right_deep_origin --config $(JAW_RIGID) $(JAW_Q) --summary $@ -o $(OUT)/$*/bite-rigid.csv
.PHONY: rigid
rigid: $(OUT)/rigid.md
$(OUT)/rigid.md $(OUT)/rigid.json &: $(foreach r,$(RUNS),$(OUT)/$(r)/bite-rigid.json $(OUT)/$(r)/bite.json) scripts/jaw_rigid.py
	$(PYTHON) scripts/jaw_rigid.py $(OUT) $(RUNS)

# Territory metrics of the right masseter on its section (Sect. 2.3.4), recruited = active at any time.
$(OUT)/%/territory.json $(OUT)/%/fibres.csv: $(OUT)/scaffolds-right.h5 $(OUT)/%/innervation-right.h5 $(OUT)/activity.h5 $(JAW_CONFIG)/territory.json
	$(BIN)/metrics territory $(OUT)/scaffolds-right.h5 $(OUT)/$*/innervation-right.h5 --activity $(OUT)/activity.h5 \
	  --config $(JAW_CONFIG)/territory.json --seed $(SEED) --fibres-csv $(OUT)/$*/fibres.csv $(JAW_Q) -o $(OUT)/$*/territory.json
endif

jaw-convergence: $(foreach s,$(JAW_CONV_SIZES),$(JAW_OUT)/conv-$(s)/max/bite.json $(JAW_OUT)/conv-$(s)/angles.json)
	$(PYTHON) scripts/jaw_convergence.py $(JAW_OUT) $(JAW_CONV_SIZES)

jaw-clean:
	rm -rf $(JAW_OUT)

# The study's material and fibres, for bench_jaw (make -s -f jaw.mk jaw-defaults).
jaw-defaults:
	@echo $(JAW_MATERIAL) $(JAW_FIBRES)
