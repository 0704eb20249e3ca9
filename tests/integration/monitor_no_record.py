"""`cadmus run` with the monitor on a scenario that records nothing: the page's
layout must still list the plant's recordable variables and name the
scenario's first plot (before, the columns came only from a recording)."""
import json
import re
import subprocess
import sys
import time
import urllib.request

cadmus, scenario = sys.argv[1:3]
p = subprocess.Popen([cadmus, "run", scenario], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
url = None
deadline = time.monotonic() + 120
while url is None and time.monotonic() < deadline:
    line = p.stdout.readline()
    if not line:
        break
    m = re.search(r"monitor: (http://\S+)", line)
    if m:
        url = m.group(1)
ok = url is not None
if ok:
    with urllib.request.urlopen(url + "api/layout", timeout=10) as r:
        layout = json.load(r)
    names = [c["name"] for c in layout["columns"]]
    print("columns:", names, "default plots:", layout["default_plots"], "view:", layout["view"])
    # The spindle has a theta, but its scenario names no 3D view: none is guessed.
    ok = "omega" in names and "theta" in names and layout["default_plots"] == [["omega"]] and layout["view"] == "none"
rest = p.communicate(timeout=60)[0]
ok = ok and p.returncode == 0 and "run finished" in rest
print("monitor without a recording:", "ok" if ok else "FAILED\n" + rest)
sys.exit(0 if ok else 1)
