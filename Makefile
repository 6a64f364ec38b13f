# Two entry points (see README): `make demo` and `make test`. Both install missing Debian
# packages, configure and build first.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all setup configure build demo test bench fuzz format clean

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

# Bounded fuzz runs, then the unit, golden, synthetic and real-data tests (CTest's summary
# closes the output).
test: build
	@bash scripts/fuzz.sh
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600

bench: build
	$(BUILD)/bench/mannequin_bench

format:
	find . -path ./build -prune -o \( -name '*.cc' -o -name '*.h' \) -print | grep -v '^./build' | xargs clang-format -i

clean:
	rm -rf $(BUILD)
