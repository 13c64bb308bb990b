# The suite's commands. Each one does its own set-up on a fresh Debian 12 machine.
.PHONY: setup build test demo bench fuzz lint clean format

# Build parallelism: make JOBS=1, or PDR_JOBS=1 in the environment (default 2).
JOBS ?= $(or $(PDR_JOBS),2)
export PDR_JOBS := $(JOBS)

setup:
	@scripts/setup.sh

build: setup
	@scripts/build.sh

test: build
	@scripts/test.sh

demo: build
	@scripts/demo.sh

bench: build
	@scripts/bench.sh

fuzz: setup
	@scripts/fuzz.sh

lint: build
	@scripts/lint.sh

format:
	@git ls-files -- '*.c' '*.cpp' '*.h' '*.hpp' | xargs clang-format -i

clean:
	rm -rf .ws
