"""docs/tutorial.md, word for word: every file it shows is written, every command
block marked `<!-- tutorial: run -->` runs in one shell, in order, as a reader would
type them (a `run fails` block must fail), and each `<!-- tutorial: output -->` block's
lines must appear in what its commands printed, in order. The reader's clone is a folder
~/cadmus under a fresh HOME that links to this source tree's firmware/ and this build.
The one command not run is `make build`: this test runs inside that build.

The reader's `cc` is the system's, unless the build's C flags are not empty (the
sanitizer build's): its firmware library then carries their instrumentation, so `cc`
is that build's compiler with those flags, as a reader's own build of it would need.

usage: tutorial.py SOURCE_DIR BUILD_DIR WORK_DIR [C_COMPILER C_FLAGS]"""
import os
import re
import shutil
import subprocess
import sys

source, build, work = sys.argv[1:4]
doc_path = os.path.join(source, "docs", "tutorial.md")
doc = open(doc_path).read()
blocks = re.findall(r"<!-- tutorial: (file \S+|run fails|run|output) -->\n```[a-z]*\n(.*?)```", doc, re.S)

home = os.path.join(work, "home")
shutil.rmtree(work, ignore_errors=True)
clone = os.path.join(home, "cadmus")
os.makedirs(clone)
os.symlink(os.path.join(source, "firmware"), os.path.join(clone, "firmware"))
os.symlink(build, os.path.join(clone, "build"))
folder = os.path.join(home, "heater")
os.makedirs(folder)

script = ["set -o pipefail"]
runs = []  # [kind, expected output lines]
for kind, text in blocks:
    if kind.startswith("file "):
        with open(os.path.join(folder, kind[5:]), "w") as f:
            f.write(text)
    elif kind == "output":
        assert runs, "an output block before any command"
        runs[-1][1].extend(line for line in text.splitlines() if line.strip())
    else:
        i = len(runs)
        runs.append([kind, []])
        script.append(f"echo '@@@ begin {i}'")
        if kind == "run":
            script.append(text.rstrip() + f"\nstatus=$?; echo \"@@@ end {i} $status\"")
        else:  # a mistake made on purpose: it must fail, and changes nothing for what follows
            script.append(f"( {text.rstrip()}\n)\nstatus=$?; echo \"@@@ end {i} $status\"")

files = [k for k, _ in blocks if k.startswith("file ")]
failures = []
if len(files) < 5 or len(runs) < 10:
    failures.append(f"{doc_path}: only {len(files)} files and {len(runs)} commands found")

path = "/usr/bin:/bin"
c_compiler, c_flags = (sys.argv[4:6] + ["", ""])[:2]
if c_flags.strip():
    tools = os.path.join(work, "bin")
    os.makedirs(tools)
    with open(os.path.join(tools, "cc"), "w") as f:
        f.write(f'#!/bin/sh\nexec {c_compiler} {c_flags} "$@"\n')
    os.chmod(os.path.join(tools, "cc"), 0o755)
    path = f"{tools}:{path}"
env = {"HOME": home, "PATH": path, "LC_ALL": "C", "MPLBACKEND": "Agg"}
done = subprocess.run(["bash", "-c", "\n".join(script)], cwd=home, env=env, capture_output=True, text=True,
                      timeout=900)
output = done.stdout + done.stderr  # stderr lines are checked by content, not position
parts = re.split(r"@@@ begin (\d+)\n", done.stdout)
printed = {int(parts[i]): parts[i + 1] for i in range(1, len(parts) - 1, 2)}

for i, (kind, expected) in enumerate(runs):
    text = printed.get(i)
    if text is None:
        failures.append(f"command block {i} did not run")
        continue
    end = re.search(r"@@@ end \d+ (\d+)", text)
    status = int(end.group(1)) if end else None
    if kind == "run" and status != 0:
        failures.append(f"command block {i} failed (status {status}):\n{text}")
    if kind == "run fails" and status == 0:
        failures.append(f"command block {i} should fail but succeeded:\n{text}")
    # The block's own stdout, then stderr as a whole (the shell writes it apart).
    lines = text.splitlines() + done.stderr.splitlines()
    at = 0
    for want in expected:
        while at < len(lines) and want.strip() not in lines[at]:
            at += 1
        if at == len(lines):
            failures.append(f"command block {i}: expected '{want.strip()}' in what it printed:\n{text}")
            break
        at += 1

for f in failures:
    print("FAIL:", f)
if not os.path.exists(os.path.join(folder, "heater.png")):
    print("FAIL: plot.py wrote no heater.png")
    failures.append("png")
if failures:
    print("stderr of the whole session:\n" + done.stderr)
    sys.exit(1)
print(f"tutorial: {len(files)} files, {len(runs)} command blocks, all as the page says")
