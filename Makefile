# Two entry points (see README): `make demo` and `make test`. Both install missing Debian
# packages, configure and build first.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all setup configure build demo test bench fuzz fuzz-long format clean

all: build

setup:
	@bash scripts/setup.sh

$(BUILD)/CMakeCache.txt: | setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: setup $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The full pipeline on the built-in fixtures; prints where the outputs and report are.
demo: build
	$(BUILD)/app/mannequin demo --out out/demo

# Bounded fuzz runs (10 s per target, two at a time), then the unit, golden, synthetic and
# real-data tests (CTest's summary closes the output).
test: build
	@bash scripts/fuzz.sh
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600

# The bounded fuzz run alone (FUZZ_SECONDS per target, default 10 s).
fuzz: setup
	@bash scripts/fuzz.sh

# Every fuzz target for FUZZ_SECONDS each (default 600 s), one after another; prints each
# target's executions, executions per second and coverage (figures: fuzz/README.md).
fuzz-long: setup
	@bash scripts/fuzz.sh --long

bench: build
	$(BUILD)/bench/mannequin_bench

format:
	find . -path ./build -prune -o \( -name '*.cc' -o -name '*.h' \) -print | grep -v '^./build' | xargs clang-format -i

clean:
	rm -rf $(BUILD)
