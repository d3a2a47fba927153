# shockfrac: the two quick-start commands are `make demo` and `make test`.
BUILD   ?= build
JOBS    ?= $(shell nproc)
BIN     := $(BUILD)/bin/shockfrac
CTEST_ARGS ?=

.PHONY: all deps configure build test demo bench validate format clean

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
