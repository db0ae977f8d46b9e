# sphflume: the user's front door. `make demo` and `make test` do all set-up on a fresh
# Debian 12 machine (they install what is missing, configure and build).
BUILD   ?= build
OUT     ?= out
JOBS    ?= $(shell nproc)
SPHFLUME = $(BUILD)/sphflume
# The studies are those the built sphflume registers (`sphflume study --list`: one file each under
# src/studies/); their base scenes are under studies/. accuracy-cost gathers the runs of others, so
# `make studies` runs it last.
STUDIES  = $(shell $(SPHFLUME) study --list 2>/dev/null | cut -d' ' -f1)
# FULL=1: every study in its full form (adds the finest resolutions; hours).
FORM     = $(if $(FULL),--full,)
# BACKEND=slurm: a study's runs as a Slurm job array (sphflume study --backend slurm; the run
# cache out/cache/runs on a filesystem the nodes share); SLURM_ARGS adds its options, e.g.
# SLURM_ARGS="--partition=long --time=12:00:00 --cpus-per-task=4". `make studies BACKEND=slurm`
# submits every study's runs as one array, then analyses each study.
BACKEND ?= local
RUN_ON   = $(if $(filter slurm,$(BACKEND)),--backend slurm $(SLURM_ARGS),)

.PHONY: all deps build demo test test-sanitize fuzz bench previews report studies plan clean help

all: build

help:
	@echo "make demo      install, build, run validation case 1 with the modern preset into $(OUT)/demo/,"
	@echo "               with the thesis preset into $(OUT)/demo/thesis/ and as potential flow (the reference"
	@echo "               tank) into $(OUT)/demo/reference/, each drawn beside another (figures included)"
	@echo "make test      install, build, run every test (ctest)"
	@echo "make test-sanitize  the unit, short regression and stability tests built with ASan + UBSan ($(BUILD)-sanitize/)"
	@echo "make fuzz      fuzz the scene reader with libFuzzer for FUZZ_SECONDS (600); corpus in tests/fuzz/corpus"
	@echo "make bench     throughput and effect costs; writes $(OUT)/bench/bench.json"
	@echo "make previews  draw every study's base scene as built (sphflume preview) into $(OUT)/previews/"
	@echo "make report    build $(OUT)/report/report.pdf (installs TeX on first use)"
	@echo "make studies   run every study (standard forms; FULL=1: full forms, hours); make study-<name> runs one"
	@echo "               (the studies: $(SPHFLUME) study --list)"
	@echo "make plan      run nothing: every study's runs (FULL=1: full forms), which the run cache holds, and the"
	@echo "               core-hours of the rest (sphflume study all --plan)"
	@echo "               BACKEND=slurm (make studies, make study-<name>): the runs as a Slurm job array; SLURM_ARGS"
	@echo "               adds sbatch options (\"--partition=P --time=HH:MM:SS\"); see README, On a cluster"
	@echo "make clean     remove $(BUILD)/ and $(OUT)/"

deps:
	@tools/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: deps $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS)

# The demo: validation case 1 with the modern preset (sphflume's production scheme) into
# $(OUT)/demo/, the thesis's scheme on the same flume into $(OUT)/demo/thesis/, drawn beside it,
# and the potential-flow reference tank into $(OUT)/demo/reference/, drawn beside the modern run.
demo: build
	$(SPHFLUME) run scenes/demo_thesis.toml --out $(OUT)/demo/thesis --no-frames
	$(SPHFLUME) run scenes/demo.toml --out $(OUT)/demo --beside $(OUT)/demo/thesis
	$(SPHFLUME) reference scenes/demo.toml --out $(OUT)/demo/reference --beside $(OUT)/demo

test: build
	cd $(BUILD) && ctest --output-on-failure -j 1

# AddressSanitizer + UndefinedBehaviorSanitizer build of everything; runs the tests labelled
# unit, regression-short and stability (test_piston_wave, the one long regression, is left out).
SANITIZE_BUILD = $(BUILD)-sanitize
test-sanitize: deps
	@cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPHFLUME_SANITIZE=ON >/dev/null
	@cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j 1 -L 'unit|regression-short|stability'

# libFuzzer on the scene reader (clang, ASan + UBSan): new inputs that reach new code are
# kept in tests/fuzz/corpus; a crash leaves its input in $(OUT)/fuzz/ and fails the target.
FUZZ_SECONDS ?= 600
FUZZ_BUILD = $(BUILD)-fuzz
fuzz:
	@tools/install-deps.sh fuzz
	@cmake -S . -B $(FUZZ_BUILD) -DSPHFLUME_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug >/dev/null
	@cmake --build $(FUZZ_BUILD) -j $(JOBS)
	@mkdir -p $(OUT)/fuzz
	@echo "fuzzing the scene reader for $(FUZZ_SECONDS) s (log: $(OUT)/fuzz/fuzz.log)"
	@$(FUZZ_BUILD)/fuzz_scene -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=2048 -max_len=8192 -timeout=10 \
	  -print_final_stats=1 -artifact_prefix=$(OUT)/fuzz/ tests/fuzz/corpus >$(OUT)/fuzz/fuzz.log 2>&1; rc=$$?; \
	  grep -E "^#[0-9]+.*(DONE|pulse)|ERROR|SUMMARY|stat::number_of_executed_units|stat::peak_rss" $(OUT)/fuzz/fuzz.log | tail -n 6; exit $$rc

bench: build
	$(SPHFLUME) bench --json $(OUT)/bench/bench.json

# The flumes as built (thesis Figs. 4, 5, 14): every study's base scene drawn by `sphflume preview`
# into $(OUT)/previews/ (PDF for the report, PNG to look at).
PREVIEWS = wave-decay:studies/wave-decay/base.toml validation-case1:studies/validation/case1.toml \
           validation-case2:studies/validation/case2.toml breakwater:studies/breakwater/base.toml \
           dambreak:studies/stability/dambreak_front.toml steps-and-corners:studies/stability/steps_and_corners.toml \
           runup-beach:studies/runup/beach_1_2.75.toml
OPEN_BOUNDARY = --set 'absorber.start_m=26.67' --set 'absorber.length_m=9.73' --set 'absorber.spacing=3'
previews: build
	@mkdir -p $(OUT)/previews
	@for p in $(PREVIEWS); do for ext in pdf png; do \
	  $(SPHFLUME) preview $${p#*:} --out $(OUT)/previews/$${p%%:*}.$$ext 2>/dev/null || exit 1; done; done
	@for t in vertical_plates horizontal_plates lattice; do for ext in pdf png; do \
	  $(SPHFLUME) preview studies/open-boundary/base.toml --set "absorber.type=\"$$t\"" $(OPEN_BOUNDARY) \
	    --out $(OUT)/previews/open-boundary-$$t.$$ext 2>/dev/null || exit 1; done; done
	@echo "written $(OUT)/previews/ (one PDF and PNG per study base scene)"

report: build
	@tools/install-deps.sh report
	@test -f $(OUT)/demo/summary.json || $(MAKE) demo
	@$(SPHFLUME) theory figures --out $(OUT)/theory
	@$(MAKE) --no-print-directory previews
	@mkdir -p $(OUT)/report
	@$(SPHFLUME) claims --studies $(OUT)/studies --out $(OUT)/report/claims.tex >/dev/null
	@$(SPHFLUME) study --sections $(OUT)/report/studies.tex
	cd report && TEXINPUTS=.:../$(OUT)//: latexmk -pdf -interaction=nonstopmode -halt-on-error \
	  -outdir=../$(OUT)/report report.tex >../$(OUT)/report/latexmk.log 2>&1 \
	  || (tail -n 40 ../$(OUT)/report/latexmk.log; exit 1)
	@echo "written $(OUT)/report/report.pdf"

# `make studies` runs every study in its standard form (the thesis's resolutions and one finer
# production resolution), one after the other (each runs its independent runs in parallel);
# `make studies FULL=1` the full forms. study-accuracy-cost gathers the runs of validation,
# smoothing-length and particle-count, so it comes last and runs them first when missing.
studies: build
ifeq ($(BACKEND),slurm)
	@$(SPHFLUME) study all --out $(OUT)/studies --cache $(OUT)/cache/runs $(FORM) $(RUN_ON); rc=$$?; [ $$rc -eq 0 ] || [ $$rc -eq 4 ]
else
	@for s in $(filter-out accuracy-cost,$(STUDIES)) accuracy-cost; do $(MAKE) --no-print-directory study-$$s || exit 1; done
endif

# What `make studies` would run and cost, running nothing (FULL=1: the full forms).
plan: build
	@$(SPHFLUME) study all --plan --cache $(OUT)/cache/runs $(FORM)

# A study's exit code 4 means it ran and some metric misses its tolerance: its verdict.json
# says which; that is a result, not a failure of make.
study-%: build
	@$(SPHFLUME) study $* --out $(OUT)/studies/$* --cache $(OUT)/cache/runs $(FORM) $(RUN_ON); rc=$$?; [ $$rc -eq 0 ] || [ $$rc -eq 4 ]

ACCURACY_SOURCES = validation smoothing-length particle-count
study-accuracy-cost: $(foreach s,$(ACCURACY_SOURCES),$(OUT)/studies/$(s)/runs.json)
$(foreach s,$(ACCURACY_SOURCES),$(OUT)/studies/$(s)/runs.json): $(OUT)/studies/%/runs.json: | build
	@test -f $@ || $(MAKE) --no-print-directory study-$*

clean:
	rm -rf $(BUILD) $(OUT)
