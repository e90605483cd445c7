# Thin wrapper over CMake: `make demo` and `make test` are the README's contract.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)

.PHONY: demo test build deps clean

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release > $(BUILD_DIR).configure.log 2>&1 || (cat $(BUILD_DIR).configure.log; exit 1)
	@cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	@bash scripts/run-demo.sh $(BUILD_DIR)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -LE slow

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log
