# The front door. Every target first makes sure the Debian packages are there (scripts/install-deps.sh).
#
#   make demo    the main job: a paper experiment end to end on shipped data (outputs in out/demo/)
#   make test    every test (unit, real-data, CLI, install), Release build
#   make test-asan  every test under AddressSanitizer and UBSan (-O1 -g with assertions, build-asan/; slow, not in `make test`)
#   make build   Release build; the tool is build/bin/rampart
#   make bench   the benchmarks (Release), figures for docs/PERFORMANCE.md
#   make fuzz    every libFuzzer target for FUZZ_SECONDS seconds each (clang)
#   make format  clang-format every C++ file

FUZZ_SECONDS ?= 20
JOBS ?= 2

.PHONY: all deps build demo test test-asan bench fuzz format clean

all: build

deps:
	@scripts/install-deps.sh

build: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

demo: build
	@scripts/demo.sh

test: build
	@ctest --preset release

test-asan: deps
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j $(JOBS)
	@ctest --preset asan

bench: build
	@scripts/run-benchmarks.sh

fuzz: deps
	@cmake --preset fuzz >/dev/null
	@cmake --build --preset fuzz -j $(JOBS) --target fuzzers
	@scripts/run-fuzzers.sh $(FUZZ_SECONDS)

format:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	rm -rf build build-debug build-asan build-fuzz out
