#!/usr/bin/env bash
# Synthesises the iCEBreaker bitstream: yosys (synth_ice40 with the DSPs), nextpnr-ice40
# (place and route at 12 MHz, failing if timing is not met) and icepack.
#   hw/tools/synth.sh OUT_DIR GENERATED_DIR
# Writes OUT_DIR/icebreaker_top.bin and OUT_DIR/report.json, and prints the utilisation
# and the achieved clock. `cmake --build build --target hw_bitstream` runs it.
set -euo pipefail
out=$1
generated=$2
hw=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
rtl=(encoder_emulator duty_divider pwm_receiver synced_pwm_receiver uart_rx uart_tx byte_fifo
     protoc16_bridge spindle_solver spindle_hil)
sources=()
for m in "${rtl[@]}"; do sources+=("$hw/rtl/$m.v"); done
sources+=("$hw/board/icebreaker_top.v")

yosys -q -l "$out/yosys.log" -p "read_verilog -sv -I$generated -I$hw/rtl ${sources[*]}; \
  synth_ice40 -dsp -top icebreaker_top -json $out/icebreaker_top.json"
nextpnr-ice40 -q --up5k --package sg48 --pcf "$hw/board/icebreaker.pcf" --freq 12 \
  --json "$out/icebreaker_top.json" --asc "$out/icebreaker_top.asc" \
  --report "$out/report.json" --log "$out/nextpnr.log" --seed 1
icepack "$out/icebreaker_top.asc" "$out/icebreaker_top.bin"

python3 - "$out/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
u = r["utilization"]
for cell in ("ICESTORM_LC", "SB_DFF", "ICESTORM_RAM", "ICESTORM_DSP", "ICESTORM_SPRAM", "SB_IO"):
    if cell in u:
        print(f"{cell}: {u[cell]['used']} / {u[cell]['available']}")
for name, f in r["fmax"].items():
    ok = f["achieved"] >= f["constraint"]
    print(f"clock {name}: achieved {f['achieved']:.2f} MHz, constraint {f['constraint']:.2f} MHz: "
          f"{'PASS' if ok else 'FAIL'}")
    if not ok:
        sys.exit(1)
PY
echo "bitstream: $out/icebreaker_top.bin"
