# The README's commands. Each target installs what is missing (tools/setup.sh)
# and builds first, so it works alone on a fresh Debian machine.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all setup configure build run test bench clean

all: build

setup:
	@tools/setup.sh

configure: setup
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The main job: the most complete demo the project has, ending on its own.
run: build
	@$(BUILD)/apps/cadmus/cadmus demo spindle

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	@bench/run_steppers.sh $(BUILD)/bench/cadmus_bench $(BUILD)/bench/steppers.json

clean:
	rm -rf $(BUILD)
