# Convenience targets; everything is plain CMake underneath (see README.md).
#   make run    install dependencies, build, run the bundled example graph
#   make test   install dependencies, build, run the whole test suite
BUILD ?= build
JOBS ?= $(shell nproc)
EXAMPLE ?= graphs/dome.json

.PHONY: all deps configure build run test docs bench format clean

all: build

deps:
	scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD) -j$(JOBS)

run: build
	$(BUILD)/vaultgraph run $(EXAMPLE) --out out/$(basename $(notdir $(EXAMPLE))) --format all --stats
	@echo "outputs written to out/$(basename $(notdir $(EXAMPLE)))/"

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

docs: build
	$(BUILD)/vaultgraph nodes --markdown > docs/nodes.md

bench: build
	$(BUILD)/bench/engine/engine_bench

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) out
