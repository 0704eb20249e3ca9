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

# The main job: the most complete demo the project has, ending on its own:
# the spindle speed loop closed by the reference controller over a pty pair,
# the controller as timing master, then a table from the recording.
run: build
	@$(BUILD)/apps/cadmus/cadmus run scenarios/spindle/scenario_lockstep_pty.yaml \
	  --record $(BUILD)/spindle_lockstep_pty.csv
	@echo
	@echo "from $(BUILD)/spindle_lockstep_pty.csv, every 0.25 s:"
	@awk -F, 'NR == 1 { printf "%8s %10s %12s %12s\n", "t [s]", "speed", "torque cmd", "load" } \
	  NR > 1 && (NR - 2) % 250 == 0 { printf "%8.3f %6.1f rpm %8.3f N m %8.3f N m\n", $$1, $$7, $$4, $$5 }' \
	  $(BUILD)/spindle_lockstep_pty.csv

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	@bench/run_steppers.sh $(BUILD)/bench/cadmus_bench $(BUILD)/bench/steppers.json
	@bench/run_links.sh $(BUILD)/bench/cadmus_bench_links $(BUILD)/bench/links.json
	@bench/run_realtime.sh $(BUILD)/apps/cadmus/cadmus $(BUILD)/bench/realtime

clean:
	rm -rf $(BUILD)
