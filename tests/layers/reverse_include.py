#!/usr/bin/env python3
"""Layers the build enforces (docs/architecture.md "Layers"): a source of a
lower layer, compiled with exactly the flags the build gives that layer, must
not find the headers of a layer above it, while its own and its dependencies'
headers compile. Each case takes a real source's command from
compile_commands.json and swaps the source for a scratch file."""
import json
import os
import shlex
import subprocess
import sys
import tempfile

build, source_dir = sys.argv[1], sys.argv[2]
commands = json.load(open(os.path.join(build, "compile_commands.json")))


def command_for(source):
    path = os.path.join(source_dir, source)
    for c in commands:
        if os.path.realpath(c["file"]) == os.path.realpath(path):
            return c
    sys.exit(f"FAIL: {source} is not in compile_commands.json")


def compiles(source, include):
    c = command_for(source)
    args = shlex.split(c["command"]) if "command" in c else list(c["arguments"])
    with tempfile.TemporaryDirectory() as work:
        scratch = os.path.join(work, "scratch.cpp")
        with open(scratch, "w") as f:
            f.write(f'#include "{include}"\nint scratch_function() {{ return 0; }}\n')
        out = os.path.join(work, "scratch.o")
        # The real source's flags; its file and output replaced by the scratch one's.
        fixed, skip = [], False
        for a in args:
            if skip:
                skip = False
                continue
            if a == "-o":
                skip = True
                continue
            if a == "-c" or os.path.realpath(a) == os.path.realpath(os.path.join(source_dir, source)):
                continue
            if a.startswith("-o") and len(a) > 2:
                continue
            fixed.append(a)
        # The launcher (ccache) if any stays first; the compiler follows.
        fixed += ["-fsyntax-only", scratch]
        r = subprocess.run(fixed, cwd=c["directory"], capture_output=True, text=True)
        return r.returncode == 0, r.stderr


def compiled(*sources):
    """The first of these sources the build compiles (a layer built one way or another)."""
    for source in sources:
        path = os.path.realpath(os.path.join(source_dir, source))
        if any(os.path.realpath(c["file"]) == path for c in commands):
            return source
    sys.exit(f"FAIL: none of {sources} is in compile_commands.json")


verilated_source = compiled("src/verilated/cores.cpp", "src/verilated/no_cores.cpp")
failures = 0
cases = [
    (verilated_source, "cadmus/emulate/pwm_line.hpp", "cadmus/link/register_map.hpp"),
    ("src/link/register_map.cpp", "cadmus/verilated/cores.hpp", "scenario/scenario_spec.hpp"),
    # (a source of the layer, a header it may include, one it must not)
    ("src/link/udp_link.cpp", "cadmus/emulate/encoder_emulator.hpp", "run/executive.hpp"),
    ("src/link/udp_link.cpp", "cadmus/link/register_map.hpp", "cadmus/session.hpp"),
    ("src/record/recording.cpp", "cadmus/plant/plant.hpp", "cadmus/run/run_report.hpp"),
    ("src/plantdef/build_plant.cpp", "plantdef/diagnostics.hpp", "scenario/scenario_spec.hpp"),
    ("src/run/executive.cpp", "scenario/scenario_spec.hpp", "monitor/monitor_json.hpp"),
    ("src/monitor/monitor_server.cpp", "run/executive.hpp", "session/session_impl.hpp"),
    ("src/solve/discretise.cpp", "cadmus/model/friction/coulomb.hpp", "cadmus/plant/plant.hpp"),
    ("apps/cadmus/main.cpp", "cadmus/session.hpp", "run/executive.hpp"),
    ("src/session/session.cpp", "cadmus/run/run_report.hpp", "cadmus/campaign/campaign.hpp"),
    ("src/campaign/worker.cpp", "scenario/section_reader.hpp", "campaign_command.hpp"),
    ("apps/cadmus/campaign_command.cpp", "cadmus/campaign/backends.hpp", "campaign/campaign_reader.hpp"),
]
for source, allowed, forbidden in cases:
    ok, err = compiles(source, allowed)
    if not ok:
        print(f"FAIL: {source} cannot include {allowed}, which its layer may use:\n{err[:600]}")
        failures += 1
    ok, _ = compiles(source, forbidden)
    if ok:
        print(f"FAIL: {source} compiles with {forbidden}, a header of a layer above it")
        failures += 1
    else:
        print(f"ok: {source}: {allowed} found, {forbidden} refused")
print(f"{len(cases) * 2 - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)
