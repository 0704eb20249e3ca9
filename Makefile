# The README's commands. Each target installs what is missing (tools/setup.sh)
# and builds first, so it works alone on a fresh Debian machine.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all setup configure build run test bench clean sanitize-build sanitize sanitize-all tsan fuzz-long soak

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

# Every test of the normal build, then the unit tests again under AddressSanitizer and
# UndefinedBehaviorSanitizer and a short run of each fuzz target (docs/reliability.md).
test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)
	@$(MAKE) --no-print-directory sanitize

# A second build with clang: ASan + UBSan (any undefined behaviour aborts) on all the
# code, libFuzzer coverage on it, the fuzz targets linked with libFuzzer.
SAN_BUILD ?= build-sanitize
SAN_FLAGS = -fsanitize=address,undefined -fno-sanitize-recover=undefined \
  -fsanitize=fuzzer-no-link -fno-omit-frame-pointer
SAN_LINK = -fsanitize=address,undefined
export ASAN_OPTIONS ?= detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS ?= print_stacktrace=1:halt_on_error=1
sanitize-build: setup
	@CC=clang CXX=clang++ cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCADMUS_BUILD_BENCH=OFF -DCADMUS_BUILD_WEB=OFF -DCADMUS_BUILD_HW=OFF -DCADMUS_BUILD_PYTHON=OFF \
	  -DCADMUS_FUZZ=ON \
	  -DCMAKE_TARGET_MESSAGES=OFF \
	  -DCMAKE_C_FLAGS="$(SAN_FLAGS)" -DCMAKE_CXX_FLAGS="$(SAN_FLAGS)" \
	  -DCMAKE_EXE_LINKER_FLAGS="$(SAN_LINK)" -DCMAKE_SHARED_LINKER_FLAGS="$(SAN_LINK)" > /dev/null
	@cmake --build $(SAN_BUILD) -j $(JOBS) -- --no-print-directory

# The unit tests under ASan + UBSan, and each fuzz target for a fixed number of runs.
sanitize: sanitize-build
	@ctest --test-dir $(SAN_BUILD) -L 'unit|fuzz' --output-on-failure -j $(JOBS)

# The unit and integration tests under ASan + UBSan.
sanitize-all: sanitize-build
	@ctest --test-dir $(SAN_BUILD) -L 'unit|integration|fuzz' --output-on-failure -j $(JOBS)

# ThreadSanitizer over the threaded parts: recording, monitor, links, executive. The
# allocation-counting tests are left out: TSan's runtime owns operator new.
TSAN_BUILD ?= build-tsan
TSAN_TESTS ?= Record|Monitor|Udp|Serial|Protoc16|Modbus|Executive|Session|LiveStatus|CommandQueue
export TSAN_OPTIONS ?= halt_on_error=1:second_deadlock_stack=1
tsan: setup
	@CC=clang CXX=clang++ cmake -S . -B $(TSAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCADMUS_BUILD_BENCH=OFF -DCADMUS_BUILD_WEB=OFF -DCADMUS_BUILD_HW=OFF -DCADMUS_BUILD_PYTHON=OFF \
	  -DCMAKE_TARGET_MESSAGES=OFF -DCMAKE_C_FLAGS="-fsanitize=thread" -DCMAKE_CXX_FLAGS="-fsanitize=thread" \
	  -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread > /dev/null
	@cmake --build $(TSAN_BUILD) -j $(JOBS) -- --no-print-directory
	@ctest --test-dir $(TSAN_BUILD) -R '$(TSAN_TESTS)' -E NoAllocation --output-on-failure -j $(JOBS)

# Each fuzz target for FUZZ_RUNS executions (default 10 million), its findings kept.
FUZZ_RUNS ?= 10000000
fuzz-long: sanitize-build
	@fuzz/run_long.sh $(SAN_BUILD) $(FUZZ_RUNS)

# Long lockstep runs over UDP and a pty, paced at 1 kHz, monitor streaming and recording
# on, SOAK_S seconds each: memory, records and step rate checked (docs/reliability.md).
SOAK_S ?= 3600
soak: build
	@python3 bench/soak.py --duration $(SOAK_S) --build $(BUILD)

bench: build
	@bench/run_steppers.sh $(BUILD)/bench/cadmus_bench $(BUILD)/bench/steppers.json
	@bench/run_links.sh $(BUILD)/bench/cadmus_bench_links $(BUILD)/bench/links.json
	@bench/run_realtime.sh $(BUILD)/apps/cadmus/cadmus $(BUILD)/bench/realtime

clean:
	rm -rf $(BUILD) $(SAN_BUILD) $(TSAN_BUILD)
