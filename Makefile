# shockfrac: the two quick-start commands are `make demo` and `make test`.
BUILD   ?= build
JOBS    ?= $(shell nproc)
BIN     := $(BUILD)/bin/shockfrac
CTEST_ARGS ?=

.PHONY: all deps configure build test fuzz demo bench validate format clean

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/build.ninja: CMakeLists.txt
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

configure: deps $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) $(CTEST_ARGS)

# The fuzz tests of `make test` with FUZZ_SCALE times as many mutants (tests/regression/fuzz).
FUZZ_SCALE ?= 10
fuzz: build
	SHOCKFRAC_FUZZ_SCALE=$(FUZZ_SCALE) ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) -R Fuzz

demo: build
	@bash scripts/demo.sh $(BIN)

bench: build
	@bash scripts/bench.sh $(BUILD)

validate: build
	@bash scripts/validate.sh $(BIN)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD)
