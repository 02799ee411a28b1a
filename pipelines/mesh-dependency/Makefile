# SPDX-License-Identifier: GPL-3.0-or-later
# Mesh dependency of muscle activity (Sect. 2.3.1): a 40 mm x 40 mm cross-section with fibres every
# 100 um, innervated three ways, homogenised onto meshes of 1..100 elements per side; Eq. 16 error
# of every mesh against the reference elements (4 x 4 fibres). `make -j2`; `make SMALL=1` runs a
# 4 mm cross-section (1,600 fibres, 10 x 10 REs) in seconds.
BIN ?= ../../build/bin
# Figures are written to a unique temporary and renamed (scripts/atomic_out.sh).
ATOMIC ?= ../../scripts/atomic_out.sh
SEED ?= 1
.DELETE_ON_ERROR:

ifeq ($(SMALL),1)
L := 0.004
CONFIG := config/small
SIZES := 1 2 5 10
OUT := out/small
else
L := 0.04
CONFIG := config/full
SIZES := 1 2 4 5 8 10 20 25 40 50 100
OUT := out
endif
SPACING := 1e-4
# The reference discretisation: 4 x 4 fibres per element.
NRE := $(shell echo "$(L) $(SPACING)" | awk '{printf "%d", $$1 / $$2 / 4 + 0.5}')
DISTS := random medium minimal

ERRORS := $(foreach d,$(DISTS),$(foreach n,$(SIZES),$(OUT)/$(d)/error-$(n).json))
MAPS := $(foreach d,$(DISTS),$(OUT)/territory-$(d).png)

all: $(OUT)/errors.csv $(OUT)/errors.png $(MAPS)
	@echo "mesh-dependency: results in $(OUT)/errors.csv, figures $(OUT)/errors.png and $(OUT)/territory-*.png"

# Fibres: a one-element quad4 cross-section seeded with a 100 um lattice (the scaffolds are the seeds).
$(OUT)/cross-section.h5:
	@mkdir -p $(@D)
	$(BIN)/mesh box --cell-type quad4 --cells 1 1 1 --size $(L) $(L) $(L) -q -o $@
$(OUT)/scaffolds.h5: $(OUT)/cross-section.h5
	$(BIN)/fibre-track $< --spacing $(SPACING) -q -o $@

$(OUT)/mesh-%.h5:
	@mkdir -p $(@D)
	$(BIN)/mesh box --cell-type quad4 --cells $* $* 1 --size $(L) $(L) $(L) -q -o $@

$(OUT)/%/innervation.h5: $(OUT)/scaffolds.h5 $(CONFIG)/%.json
	@mkdir -p $(@D)
	$(BIN)/innervate $< -c $(CONFIG)/$*.json --seed $(SEED) -q -o $@

# kappa-N for distribution D: $(OUT)/D/kappa-N.h5
.SECONDEXPANSION:
$(OUT)/%.h5: $(OUT)/scaffolds.h5 $$(OUT)/$$(dir $$*)innervation.h5 $$(OUT)/mesh-$$(subst kappa-,,$$(notdir $$*)).h5 config/homogenise.json
	$(BIN)/homogenise $(OUT)/mesh-$(subst kappa-,,$(notdir $*)).h5 $< $(OUT)/$(dir $*)innervation.h5 \
	  -c config/homogenise.json -q -o $@

$(OUT)/%.json: $$(OUT)/$$(dir $$*)kappa-$(NRE).h5 $$(OUT)/$$(dir $$*)kappa-$$(subst error-,,$$(notdir $$*)).h5 config/alpha.json
	$(BIN)/metrics mesh-error $(OUT)/$(dir $*)kappa-$(NRE).h5 $(OUT)/$(dir $*)kappa-$(subst error-,,$(notdir $*)).h5 \
	  --mesh $(OUT)/mesh-$(subst error-,,$(notdir $*)).h5 \
	  -c config/alpha.json -q -o $@

$(OUT)/errors.csv: $(ERRORS)
	{ echo "distribution,elements_per_side,element_size_m,mean_error"; \
	  for d in $(DISTS); do for n in $(SIZES); do \
	    e=$$(sed -n 's/^ *"mean_error": *\([^,]*\),*$$/\1/p' $(OUT)/$$d/error-$$n.json); \
	    echo "$$d,$$n,$$(awk "BEGIN{printf \"%.6g\", $(L) / $$n}"),$$e"; \
	  done; done; } > $@.tmp.$$$$ && mv $@.tmp.$$$$ $@ || { rm -f $@.tmp.$$$$; exit 1; }

$(OUT)/errors.png: $(OUT)/errors.csv errors.gp
	$(ATOMIC) $@ gnuplot -e "csv='$<'; out='@TMP@'" errors.gp

$(OUT)/%/fibres.csv: $(OUT)/scaffolds.h5 $(OUT)/%/innervation.h5
	$(BIN)/metrics territory $^ --seed $(SEED) -q -o $(OUT)/$*/territory.json --fibres-csv $@ \
	  --units-csv $(OUT)/$*/units.csv

$(OUT)/territory-%.png: $(OUT)/%/fibres.csv territory.gp
	$(ATOMIC) $@ gnuplot -e "csv='$<'; out='@TMP@'; name='$*'; L=$(L)" territory.gp

clean:
	rm -rf $(OUT)

.PHONY: all clean
.SECONDARY:
