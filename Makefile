# Convenience targets; everything is plain CMake underneath (see README.md).
#   make run    install dependencies, build, run the bundled example graph
#   make test   install dependencies, build, run the whole test suite
#   make sanitize  the whole test suite built with ASan + UBSan (gcc) in build-sanitize/
#   make fuzz   libFuzzer harnesses (clang) in build-fuzz/, each run FUZZ_SECONDS (fuzz/README.md)
BUILD ?= build
JOBS ?= $(shell nproc)
EXAMPLE ?= graphs/dome.json

.PHONY: all deps configure build run test sanitize fuzz docs bench format clean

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

# ASan + UBSan (with float-cast-overflow; every finding aborts the test) over the whole
# project and test suite, with the CI compiler (gcc) and ccache, in its own build folder.
# -O1 -g1: line numbers in the reports at a bearable compile time. Not built or run here:
# - the Python module and its test (the module would be loaded into Debian's python3,
#   which is not built with ASan: the ASan runtime must be the first library loaded);
# - the benchmarks (timings under ASan mean nothing);
# - "install: examples/host ..." (it builds the host without the sanitizer flags against
#   the instrumented library; running the host fails, as the ASan runtime is not loaded
#   first: same reason as Python);
# - "engine: process memory ..." (it checks glibc malloc's heap, which ASan replaces by its
#   own allocator with quarantine: freed blocks are not handed out again by design; under
#   ASan configureProcessMemory() leaves malloc alone, which also spares every process start
#   the poisoning of a 6 GiB reservation, ~5 s each).
# - "docs: every example in the docs runs" (its C++ snippets are compiled without the
#   sanitizer flags against the instrumented library, like the install-host test, and its
#   Python snippets need the Python module; `make test` runs it whole).
SANITIZE_BUILD ?= build-sanitize
SANITIZE_FLAGS = -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all \
                 -fno-omit-frame-pointer
SANITIZE_EXCLUDE = ^install: examples/host|^engine: ?process memory|^docs: every example in the docs runs
sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
	  -DCMAKE_CXX_FLAGS="$(SANITIZE_FLAGS)" \
	  -DCMAKE_EXE_LINKER_FLAGS="$(SANITIZE_FLAGS)" \
	  -DCMAKE_SHARED_LINKER_FLAGS="$(SANITIZE_FLAGS)" \
	  -DVAULTGRAPH_BUILD_PYTHON=OFF -DVAULTGRAPH_BUILD_BENCH=OFF
	cmake --build $(SANITIZE_BUILD) -j$(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j$(JOBS) -E '$(SANITIZE_EXCLUDE)'

# libFuzzer harnesses (fuzz/README.md) built with clang (ASan + UBSan) in their own folder,
# then each run for FUZZ_SECONDS on its seeds; the summary is $(FUZZ_BUILD)/fuzz-summary.txt
# and the run fails when a harness found a crash (kept in $(FUZZ_BUILD)/artifacts/).
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
fuzz: deps
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DVAULTGRAPH_FUZZ=ON \
	  -DVAULTGRAPH_BUILD_TESTS=OFF -DVAULTGRAPH_BUILD_BENCH=OFF -DVAULTGRAPH_BUILD_PYTHON=OFF
	cmake --build $(FUZZ_BUILD) -j$(JOBS) --target fuzzers
	fuzz/run-fuzzers $(FUZZ_BUILD) $(FUZZ_SECONDS)

docs: build
	$(BUILD)/vaultgraph nodes --markdown > docs/nodes.md

bench: build
	$(BUILD)/bench/engine/engine_bench

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) $(FUZZ_BUILD) out
