# kneewalk front door. A fresh clone needs only `make figures` or `make test`:
# every target pulls in what it needs (packages, configure, build).
BUILD    ?= build
JOBS     ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
# CI (where CI is set, as CMake's ccache check reads it) fails on a compiler warning in the
# Release build. Not in `make sanitize`'s: at -O1 under ASan GCC 12 warns -Wmaybe-uninitialized
# inside <regex>'s std::function (src/report/report.cpp), a false positive in a standard header.
CI_FLAGS := $(if $(CI),-DKNEEWALK_WERROR=ON)

.PHONY: all deps build python check test sanitize bench figures videos golden clean format figures-all extras extras-all FORCE

KW        := $(BUILD)/bin/kneewalk
SPECS     := $(wildcard paper/specs/*.toml)
FIG_IDS   := $(basename $(notdir $(SPECS)))
FIG_PNGS  := $(FIG_IDS:%=figures/%.png)
# Studies beyond the paper (make extras): every paper/extra spec but those naming a target of
# their own (basin3d). EXTRA_PROFILE=ci applies each spec's [ci] reductions, as CI does.
EXTRA_SPECS := $(if $(wildcard paper/extra/*.toml),$(shell grep -L '^target *= *"basin3d"' paper/extra/*.toml))
EXTRA_IDS   := $(basename $(notdir $(EXTRA_SPECS)))
EXTRA_PNGS  := $(EXTRA_IDS:%=figures/%.png)
EXTRA_PROFILE ?= full
EXTRA_FLAGS := $(if $(filter ci,$(EXTRA_PROFILE)),--ci)
EXTRA_STAMP := figures/data/.extras-profile
# Data depend on the compute layers only, so a style or report change re-renders without re-simulating.
DATA_CODE := $(foreach l,model sim analysis io spec study compute,$(BUILD)/src/libkneewalk_$(l).a)

all: build

deps:
	@scripts/deps.sh core

# Ninja schedules every compile of the tree in one pool (a target's objects do not wait for the
# libraries it links), so both cores stay busy; the generator is chosen when a tree is first
# configured. Each stage of `make test` appends its wall time to $(TIMING) (scripts/timed.sh).
GENERATOR = $(if $(wildcard $(1)/CMakeCache.txt),,$(if $(shell command -v ninja),-G Ninja))
TIMING := $(BUILD)/timing.log
TIMED  := scripts/timed.sh $(TIMING)

$(BUILD)/CMakeCache.txt: | deps
	@mkdir -p $(BUILD)
	@$(TIMED) configure cmake -S . -B $(BUILD) $(call GENERATOR,$(BUILD)) $(CMAKE_FLAGS) $(CI_FLAGS) >/dev/null

build: $(BUILD)/CMakeCache.txt
	@$(TIMED) build cmake --build $(BUILD) -j $(JOBS)

# The Python module alone (build/python/kneewalk*.so; `make build` builds it too).
python: $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS) --target kneewalk_python

# The tests, and the artifact itself: CI rebuilds every figure and the report, runs the test
# suites (the report's browser test among them) and fails when a claim regresses. After the
# build, one job pool of $(JOBS) runs the figures, the CI-profile extras and the unit suites side
# by side (the unit suites never read figures/); the suites that read the figures and the report
# follow in the same pool. Ends with the timing summary and the ten slowest tests.
test:
	@rm -f $(TIMING) $(BUILD)/Testing/shard-*.xml
	@$(MAKE) --no-print-directory build
	@scripts/deps.sh browser
	@$(TIMED) pool $(MAKE) --no-print-directory -j $(JOBS) test-pool EXTRA_PROFILE=ci
	@$(TIMED) report-check $(KW) report --check
	@scripts/test-summary.py $(BUILD)

# CTest's tests in shards of one test at a time (ctest -I start,,stride), so that make's job
# server shares the cores between them and the figure jobs.
SHARDS      := 1 2 3 4 5 6 7 8
UNIT_SHARDS := $(SHARDS:%=ctest-unit-%)
REST_SHARDS := $(SHARDS:%=ctest-rest-%)
.PHONY: test-pool report-page $(UNIT_SHARDS) $(REST_SHARDS)
test-pool: report-page $(UNIT_SHARDS) $(REST_SHARDS)
report-page: figures-all extras-all
	@$(TIMED) report $(KW) report
$(REST_SHARDS): report-page
$(UNIT_SHARDS): ctest-unit-%:
	@$(TIMED) ctest scripts/ctest-shard.sh $(BUILD) $* $(words $(SHARDS)) -L unit
$(REST_SHARDS): ctest-rest-%:
	@$(TIMED) ctest scripts/ctest-shard.sh $(BUILD) $* $(words $(SHARDS)) -LE unit

# The fast door for developers: the unit suites (model, simulator, analysis, plotting, command
# line, hostile input), labelled `unit` in tests/*/CMakeLists.txt. No figure pipeline.
# It builds only what those suites run (not the renderers' figure tests, Python or benchmarks).
UNIT_TARGETS := kneewalk kneewalk_cli_docs model_tests sim_tests analysis_tests plot_tests telescopic_tests cli_tests robustness_tests \
  optimize_tests extra_bif_tests extra_bif_claims_tests extra_bif_cli_tests
check: $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS) --target $(UNIT_TARGETS)
	@cd $(BUILD) && ctest -L unit --output-on-failure -j $(JOBS)

# Lays every C++ source out as .clang-format says (the sources_formatted test checks it).
format:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

# The unit suites once more under AddressSanitizer + UndefinedBehaviorSanitizer, in a build tree
# of their own; CI runs this after `make test`. Leaks inside fontconfig, OSMesa's LLVM and
# Open MPI's plugins are not ours and are suppressed (.ci/lsan.supp).
SAN_BUILD ?= build-sanitize
SAN_TARGETS := $(UNIT_TARGETS)
sanitize: deps
	@cmake -S . -B $(SAN_BUILD) $(call GENERATOR,$(SAN_BUILD)) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKNEEWALK_SANITIZE=ON >/dev/null
	@cmake --build $(SAN_BUILD) -j $(JOBS) --target $(SAN_TARGETS)
	@cd $(SAN_BUILD) && \
	  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/.ci/lsan.supp:print_suppressions=0 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest -L unit --output-on-failure -j $(JOBS)

bench: build
	@for b in $(BUILD)/bench/*/bench_*; do [ -x "$$b" ] && "$$b" --benchmark_min_time=0.2; done

# Figures: build the code, then (in a sub-make, so the libraries' new timestamps are seen)
# compute each dataset and render each figure, in parallel.
figures: build
	@$(MAKE) --no-print-directory -j $(JOBS) figures-all
	@$(KW) report

# Datasets are kept (not intermediates): they are part of the artifact.
.SECONDARY:

figures-all: $(FIG_PNGS)

figures/data/%.csv: paper/specs/%.toml $(DATA_CODE)
	@mkdir -p figures/data
	@echo "data   $*"
	@$(TIMED) figures $(KW) figure-data $* --spec $< --out figures/data

# The studies beyond the paper, through the same two stages; the report shows them apart.
extras: build
	@$(MAKE) --no-print-directory -j $(JOBS) extras-all
	@$(KW) report

extras-all: $(EXTRA_PNGS)

# Rewritten only when the profile changes, so switching full <-> ci recomputes the extras.
$(EXTRA_STAMP): FORCE
	@mkdir -p $(@D); [ "$$(cat $@ 2>/dev/null)" = "$(EXTRA_PROFILE)" ] || echo "$(EXTRA_PROFILE)" > $@

figures/data/%.csv: paper/extra/%.toml $(DATA_CODE) $(EXTRA_STAMP)
	@mkdir -p figures/data
	@echo "data   $* ($(EXTRA_PROFILE))"
	@$(TIMED) extras $(KW) figure-data $* --spec $< $(EXTRA_FLAGS) --out figures/data

# Figs. 3 and 4 read the telescopic biped's assumed parameters from the file their specs name.
figures/data/fig03.csv figures/data/fig04.csv: paper/telescopic.toml

figures/%.png: figures/data/%.csv paper/specs/%.toml $(BUILD)/render/draw/libkneewalk_draw.a $(BUILD)/render/plot/libkneewalk_plot.a
	@echo "render $*"
	@$(TIMED) figures $(KW) figure-render $* --spec paper/specs/$*.toml --data figures/data --out figures/$*

figures/%.png: figures/data/%.csv paper/extra/%.toml $(BUILD)/render/draw/libkneewalk_draw.a $(BUILD)/render/plot/libkneewalk_plot.a
	@echo "render $*"
	@$(TIMED) extras $(KW) figure-render $* --spec paper/extra/$*.toml $(EXTRA_FLAGS) --data figures/data --out figures/$*

# MP4 animations (1280x720, 60 fps): the nominal gait in both views, Section 4's double pendulum, the
# telescopic biped, and the gait beyond the flip (A_m = 1.35) with and without delayed feedback control.
videos: build
	@mkdir -p figures
	@echo "video  gait_2d" && $(KW) video --out figures/gait_2d.mp4 --poster figures/gait_2d.poster.png --view 2d --seconds 10
	@echo "video  gait_3d" && $(KW) video --out figures/gait_3d.mp4 --poster figures/gait_3d.poster.png --view 3d --seconds 10
	@echo "video  pendulum_2d" && $(KW) video --out figures/pendulum_2d.mp4 --poster figures/pendulum_2d.poster.png --subject pendulum --view 2d --seconds 8
	@echo "video  telescopic_2d" && $(KW) video --out figures/telescopic_2d.mp4 --poster figures/telescopic_2d.poster.png --subject telescopic --view 2d --seconds 10
	@echo "video  dfc_controlled" && $(KW) video --out figures/dfc_controlled.mp4 --poster figures/dfc_controlled.poster.png --view 2d --seconds 20 --Am 1.35 --scuffing ignored --dfc-gain 2 --dfc-state th1
	@echo "video  dfc_uncontrolled" && $(KW) video --out figures/dfc_uncontrolled.mp4 --poster figures/dfc_uncontrolled.poster.png --view 2d --seconds 20 --Am 1.35 --scuffing ignored

# The 3-D basin of attraction (Section 6.3): volume grid, three orthogonal planes through the
# fixed point plus a projection. Not in `make figures`: it grows as res^3 (see paper/extra/basin3d.toml).
.PHONY: basin3d
basin3d: build
	@mkdir -p figures/data
	@echo "data   basin3d" && $(KW) figure-data basin3d --spec paper/extra/basin3d.toml --out figures/data
	@echo "render basin3d" && $(KW) figure-render basin3d --spec paper/extra/basin3d.toml --data figures/data --out figures/basin3d

# Full-resolution MFPT: 10^4 walks per (R, sigma), capped at 5000 steps, as
# per-walk datasets under figures/data/mfpt_full (cluster: add --shard I/N, then mfpt-merge).
MFPT_SIGMAS ?= 0.0015 0.002 0.003
.PHONY: mfpt-full
mfpt-full: build
	@mkdir -p figures/data/mfpt_full
	@for R in 0.45 0.50 0.55; do for S in $(MFPT_SIGMAS); do \
	  $(KW) mfpt --foot-radius $$R --sigma $$S --walks 10000 --cap 5000 --scuffing ignored \
	    -o figures/data/mfpt_full/mfpt_R$${R}_s$${S}.csv || exit 1; done; done

clean:
	rm -rf $(BUILD) $(SAN_BUILD) figures/*.png figures/*.pdf figures/*.svg figures/*.mp4 figures/*.poster.png figures/*.timing.json \
	  figures/index.html figures/REPORT.md figures/data

# Rewrites the golden images of the image tests; run on purpose, inspect the diff, commit.
golden: build
	@KNEEWALK_UPDATE_GOLDEN=1 $(BUILD)/tests/draw/figure_tests >/dev/null
	@KNEEWALK_UPDATE_GOLDEN=1 $(BUILD)/tests/video/video_tests >/dev/null
	@git status --short tests/golden
