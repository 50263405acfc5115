# SPDX-License-Identifier: MIT
# Entry points of the README: `make` builds, `make demo` runs the demo, `make test` runs the fast tests.
# Each target does its own set-up on a fresh Debian bookworm machine (packages, configure, build).
JOBS ?= $(shell nproc)

.PHONY: all deps configure build demo test test-slow bench clean

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake --preset release >/dev/null

build: configure
	@cmake --build --preset release -j $(JOBS)

demo: build
	@scripts/demo.sh

test: build
	@ctest --preset fast -j $(JOBS)

test-slow: build
	@ctest --preset slow -j $(JOBS)

bench: build
	@build/bin/lumigraph bench rt

clean:
	rm -rf build build-debug build-asan out
