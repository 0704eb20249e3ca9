# The README's commands. Each target installs what is missing (tools/setup.sh)
# and builds first, so it works alone on a fresh Debian machine.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all setup configure build run test bench clean

all: build

setup:
	@tools/setup.sh

# A warm tree builds in silence: no "Built target" line per target, no
# "Entering directory" pages; what is compiled still says so.
configure: setup
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) -DCMAKE_TARGET_MESSAGES=OFF > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS) -- --no-print-directory

# The main job: the most complete demo the project has, ending on its own: the
# satellite-tracking antenna through one whole pass, the reference controller
# over a pty pair as timing master, paced at 2.5x real time so the browser
# monitor (its address is printed first) shows the pass as it happens and then
# its score for 15 s; then the score and where the recording is.
PACE ?= 2.5
run: build
	@$(BUILD)/apps/cadmus/cadmus run scenarios/antenna/antenna_lockstep_pty.yaml \
	  --monitor --pace $(PACE) --record $(BUILD)/antenna_pass.csv

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	@bench/run_steppers.sh $(BUILD)/bench/cadmus_bench $(BUILD)/bench/steppers.json
	@bench/run_links.sh $(BUILD)/bench/cadmus_bench_links $(BUILD)/bench/links.json
	@bench/run_realtime.sh $(BUILD)/apps/cadmus/cadmus $(BUILD)/bench/realtime

clean:
	rm -rf $(BUILD)
