"""`cmake --install` puts the module where the system python3 finds it: the
build installed into a staging folder (DESTDIR), the folder it chose checked
against this python3's own sys.path, and the staged copy imported by a fresh
python3 that sees neither the build tree nor PYTHONPATH, which then runs the
spindle plant offline.

usage: check_install.py BUILD_DIR STAGE_DIR SPINDLE_FOLDER"""
import os
import pathlib
import shutil
import subprocess
import sys

build, stage, spindle = (pathlib.Path(a) for a in sys.argv[1:4])
shutil.rmtree(stage, ignore_errors=True)
env = dict(os.environ, DESTDIR=str(stage))
subprocess.run(["cmake", "--install", str(build)], check=True, env=env, stdout=subprocess.DEVNULL)
inits = list(stage.rglob("cadmus/__init__.py"))
if len(inits) != 1:
    sys.exit(f"expected one installed cadmus package under {stage}, found {inits}")
site = inits[0].parent.parent
target = "/" + str(site.relative_to(stage))  # where it goes without DESTDIR
if target not in sys.path:
    sys.exit(f"installed to {target}, which {sys.executable} does not search: {sys.path}")

code = f"""
import sys
sys.path.insert(sys.path.index({target!r}), {str(site)!r})  # the staged copy in place of the real one
import cadmus
assert cadmus.__file__.startswith({str(site)!r}), cadmus.__file__
s = cadmus.open_text("plant: spindle_ode.yaml\\nclock: {{mode: offline}}\\nduration: 0.1\\ninputs: {{torque_command: 5}}\\n",
                     {str(spindle)!r})
print(s.run().name, s.steps)
"""
clean = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
out = subprocess.run([sys.executable, "-c", code], env=clean, capture_output=True, text=True, cwd="/")
if out.returncode != 0 or out.stdout.strip() != "finished 100":
    sys.exit(f"the installed module failed:\n{out.stdout}\n{out.stderr}")
print(f"installed to {target}; imported from the staged copy; ran: {out.stdout.strip()}")
