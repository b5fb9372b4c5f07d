# Top-level entry points (see README). The study DAG itself is in Makefile.pipeline.
BUILD ?= build
JOBS  ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps build test test-fast bench all-cases docs clean
.DELETE_ON_ERROR:

all: build

deps:
	./scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# Installs what is missing, builds (from scratch on a fresh clone), runs every test tier.
test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 900

bench: build
	cmake --build $(BUILD) -j $(JOBS) --target bench
	./scripts/run-bench.sh $(BUILD)

docs: build
	$(BUILD)/bin/gw-schema-doc > docs/file-formats.md

# The study of SSC-423 on the shipped data.
all-cases: build
	$(MAKE) -f Makefile.pipeline BIN=$(abspath $(BUILD))/bin all-cases

clean:
	rm -rf $(BUILD)
