# SPDX-License-Identifier: MIT
# Entry points of the README: `make` builds, `make demo` runs the demo, `make test` runs the tests (and sanitizers).
# Each target does its own set-up on a fresh Debian bookworm machine (packages, configure, build).
JOBS ?= $(shell nproc)

.PHONY: all deps configure build demo test test-quick test-asan test-tsan test-slow bench fuzz fuzz-smoke format format-check clean

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake --preset release >/dev/null

build: configure
	@cmake --build --preset release -j $(JOBS)

demo: build
	@scripts/demo.sh

# The README's test command: the formatting check, the fast tests, then again under AddressSanitizer + UBSan, then the
# parallel code under ThreadSanitizer, then a fixed list of inputs for every fuzz target. `make test-quick` runs only
# the fast tests.
test: format-check test-quick test-asan test-tsan fuzz-smoke

# Every tracked C++ file as clang-format (.clang-format) writes it; `make format` rewrites them.
format-check: deps
	@scripts/format-check.sh

format: deps
	@scripts/format-check.sh --fix

test-quick: build
	@ctest --preset fast -j $(JOBS)

test-asan: deps
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j $(JOBS)
	@ctest --preset asan -j $(JOBS)

test-tsan: deps
	@cmake --preset tsan >/dev/null
	@cmake --build --preset tsan -j $(JOBS)
	@ctest --preset tsan -j $(JOBS)

test-slow: build
	@ctest --preset slow -j $(JOBS)

bench: build
	@build/bin/lumigraph bench rt

# Fuzz targets: a second, standalone build with clang + libFuzzer + ASan/UBSan of the parsers only (fuzz/README.md).
fuzz: deps
	@cmake -S fuzz -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
	  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" \
	  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" >/dev/null
	@cmake --build build-fuzz -j $(JOBS)

# Each target over its seed corpus, its regressions and a fixed list of generated inputs (the same on every run);
# fails on any crash, leak, timeout or report.
FUZZ_RUNS ?= 2000
fuzz-smoke: fuzz
	@fuzz/smoke.sh build-fuzz/bin $(FUZZ_RUNS)

clean:
	rm -rf build build-debug build-asan build-tsan build-fuzz out
