# SPDX-License-Identifier: GPL-3.0-or-later
# The method's CEM comparison (Sect. 2.3.2) on the jaw (MODEL=jaw): the monodomain equation on
# every scaffold of both masseters (mu-activity fibres --part, one pool for both), the current at
# each fibre's innervation zone (`central`) or at all its nodes (`instantaneous`), beside the
# homogenised model (Eq. 7) of the study's first distribution, all three on one 2.5 ms grid over
# the whole protocol (0.6 s: ramp, hold, relaxation): bite force over time, time to force,
# electromechanical delay, the relaxation, the cost. The fibres vote at the scaffold points as
# kappa does (one mapping for both models).
# Included by the Makefile:
#
#   make MODEL=jaw SMALL=1 OUT=/tmp/m cem   $(OUT)/cem: summary.json, bite-force.csv, bite-force.png
CEM_CONFIG ?= config/cem.json
CEM_FE ?= config/cem-fe.json
CEM_HOMOGENISE ?= config/cem-homogenise.json
CEM := $(OUT)/cem
CEM_RUNS := homogenised cem-central cem-instantaneous

.PHONY: cem
ifeq ($(MODEL),jaw)
cem: $(CEM)/summary.json $(CEM)/bite-force.png
	@echo "masseter CEM: $(CEM)/summary.json, $(CEM)/bite-force.csv, figure $(CEM)/bite-force.png"

# The study's activity config with the CEM's keys over it: with the fibres section for
# mu-activity fibres, without it for the pool run of the homogenised model.
$(CEM)/activity-config.json $(CEM)/pool-config.json &: $(ACTIVITY) $(CEM_CONFIG) scripts/cem.py
	@mkdir -p $(CEM)
	$(PYTHON) scripts/cem.py config $(ACTIVITY) $(CEM_CONFIG) $(CEM)/activity-config.json $(CEM)/pool-config.json
$(CEM)/activity.h5: $(CEM)/pool-config.json
	$(BIN)/mu-activity --config $< $(Q) -o $@

# Both masseters' fibres, each voting only for its own heads' quadrature points; stderr keeps the
# run's cost line (scripts/cem.py reads it).
CEM_PARTS = --part left_superficial,left_deep $(OUT)/scaffolds-left.h5 $(OUT)/$(FIRST)/innervation-left.h5 \
  --part right_superficial,right_deep $(OUT)/scaffolds-right.h5 $(OUT)/$(FIRST)/innervation-right.h5
$(CEM)/activation-%.h5: $(CEM)/activity-config.json $(OUT)/mesh.h5 $(OUT)/scaffolds-left.h5 $(OUT)/scaffolds-right.h5 \
                        $(OUT)/$(FIRST)/innervation-left.h5 $(OUT)/$(FIRST)/innervation-right.h5
	$(BIN)/mu-activity fibres --config $< --mesh $(OUT)/mesh.h5 $(CEM_PARTS) --stimulation $* -o $@ \
	  2> $(CEM)/activation-$*.log || { tail -n 3 $(CEM)/activation-$*.log >&2; exit 1; }

# The first distribution's kappa with empty points filled, as the fibres fill theirs.
$(CEM)/kappa.h5: $(OUT)/mesh.h5 $(OUT)/scaffolds-left.h5 $(OUT)/scaffolds-right.h5 $(OUT)/$(FIRST)/innervation-left.h5 \
                 $(OUT)/$(FIRST)/innervation-right.h5 $(CEM_HOMOGENISE)
	$(BIN)/homogenise $< --part left_superficial,left_deep $(OUT)/scaffolds-left.h5 $(OUT)/$(FIRST)/innervation-left.h5 \
	  --part right_superficial,right_deep $(OUT)/scaffolds-right.h5 $(OUT)/$(FIRST)/innervation-right.h5 \
	  --config $(CEM_HOMOGENISE) $(Q) -o $@

CEM_SOLVE = --mesh $(OUT)/mesh.h5 --material $(JAW_CONFIG)/material.json --bc $(JAW_CONFIG)/bc.json --config $(CEM_FE) -q
$(CEM)/result-homogenised.h5: $(CEM)/kappa.h5 $(CEM)/activity.h5 $(JAW_SOLVE_IN) $(CEM_FE)
	$(BIN)/fe-solve --kappa $< --activity $(CEM)/activity.h5 $(CEM_SOLVE) -o $@
$(CEM)/result-cem-%.h5: $(CEM)/activation-%.h5 $(JAW_SOLVE_IN) $(CEM_FE)
	$(BIN)/fe-solve --activation $< $(CEM_SOLVE) -o $@

# |F| at the right molar's occlusal nodes; the clock starts at the first discharge of the pool.
$(CEM)/force-%.json: $(CEM)/result-%.h5 $(CEM)/activity.h5
	$(BIN)/metrics force --result $< --activity $(CEM)/activity.h5 --set right_occlusal \
	  --csv $(CEM)/force-$*.csv $(Q) -o $@
$(CEM)/force-%.csv: $(CEM)/force-%.json ;

$(CEM)/summary.json $(CEM)/bite-force.csv &: $(foreach r,$(CEM_RUNS),$(CEM)/force-$(r).json) \
    $(CEM)/activation-central.h5 $(CEM)/activation-instantaneous.h5 scripts/cem.py
	$(PYTHON) scripts/cem.py summary $(CEM) $(CEM_RUNS)
$(CEM)/bite-force.png: $(CEM)/bite-force.csv scripts/cem.gp
	$(ATOMIC) $@ $(GNUPLOT) -e "in='$<'; out='@TMP@'; runs='$(CEM_RUNS)'" scripts/cem.gp
else
cem:
	@echo "masseter: the CEM comparison runs on the jaw: make MODEL=jaw cem" >&2; exit 2
endif
