#!/usr/bin/env bash
# `cadmus --version` names the version in CMakeLists.txt's project() and the plant ABI
# version plant_abi.h defines, both read here from the files themselves.
set -euo pipefail
cadmus=$1 cmakelists=$2 abi_header=$3
version=$(sed -n 's/^project(cadmus VERSION \([0-9][0-9.]*\).*/\1/p' "$cmakelists")
abi=$(sed -n 's/^#define CADMUS_PLANT_ABI_VERSION \([0-9][0-9]*\)u*$/\1/p' "$abi_header")
[[ -n $version ]] || { echo "no project VERSION in $cmakelists"; exit 1; }
[[ -n $abi ]] || { echo "no CADMUS_PLANT_ABI_VERSION in $abi_header"; exit 1; }
expected="cadmus $version (plant ABI $abi)"
out=$("$cadmus" --version)
[[ $out == "$expected" ]] || { echo "got '$out', expected '$expected'"; exit 1; }
echo "cli version: ok ($out)"
