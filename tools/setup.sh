#!/usr/bin/env bash
# Installs the Debian packages Cadmus needs to build, test and benchmark.
# Idempotent: asks dpkg first and calls apt-get only for what is missing, so a
# second run costs a fraction of a second and needs no network.
set -euo pipefail

packages=(
  build-essential cmake make pkg-config   # toolchain
  libgtest-dev libgmock-dev googletest    # tests
  libbenchmark-dev                        # bench/
  libeigen3-dev                           # matrix exponential for ZOH
  libboost-dev                            # Boost.Odeint, benchmark peer only
  rt-tests                                # cyclictest, the real-time benchmark's peer
  libcli11-dev libfmt-dev                 # command line, formatting
  libyaml-cpp-dev                         # plant and scenario files, with line marks
  python3 python3-numpy python3-scipy     # independent references in tests
  python3-dev pybind11-dev python3-pybind11 python3-pytest python3-matplotlib  # the Python module, its tests, the cookbook
  libmatio-dev zlib1g-dev                 # MAT export; the recording's chunk checksums
  octave                                  # octave-cli loads the MAT exports in tests
  nlohmann-json3-dev                      # the monitor's JSON (header-only)
  nodejs                                  # the monitor UI's build (npm comes with this image's nodejs)
  chromium                                # browser tests of the monitor UI (headless)
  libmodbus-dev                           # the Modbus TCP and RTU links
  mbpoll python3-pymodbus python3-serial-asyncio  # Modbus masters the tests drive the plant with
  unzip                                   # the exported-FMU test unpacks with an independent tool
  verilator yosys nextpnr-ice40 fpga-icestorm  # hw/: Verilator tests, iCE40 bitstream
  clang libclang-rt-dev                   # make sanitize: ASan, UBSan, TSan, libFuzzer
  slurm-wlm munge                         # campaigns on Slurm; the test starts its own one-node cluster
  libzip-dev libpugixml-dev               # FMI import: the .fmu archive, its modelDescription.xml
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
# Debian's own nodejs comes without npm (some images bundle it): the monitor UI's
# build needs the command, so Debian's npm package is installed when it is absent.
command -v npm >/dev/null || missing+=(npm)

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "setup: installing missing packages: ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null; then
    SUDO=sudo
  else
    echo "setup: not root and no sudo; install these as root: ${missing[*]}" >&2
    exit 1
  fi
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
