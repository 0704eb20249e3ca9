#!/usr/bin/env python3
"""Soak test: long lockstep runs with the monitor open (a client on its event stream)
and recording on, one over UDP and one over a pty, each for DURATION seconds of
simulated time paced at real time (the reference controller answers each 1 ms step:
1 kHz). While each runs, its resident memory (VmRSS from /proc) and its step count
(the monitor's /api/status) are sampled; afterwards its recording is read back.

Checks, each printed in the table:
  memory flat   RSS at the end within 4 MiB of RSS after the warm-up (the monitor's
                40 s of history fills the first 40 s; the warm-up is 60 s, or 10 % of
                a run longer than 10 min, or a third of one shorter than 3 min)
  records       the run made DURATION / 1 ms steps; the log exported in full (exit 0,
                no gap) holds one row per step and the first, steps 0, 1, 2, ... with
                none missing
  step rate     every sampling interval after the first ran at >= 90 % of 1000 steps/s

usage: bench/soak.py [--duration S] [--build DIR] [--out DIR] [--sample S]
Not part of `make test`; `make soak SOAK_S=3600` runs it (docs/reliability.md).
"""
import argparse
import json
import os
import re
import subprocess
import sys
import threading
import time
import urllib.request

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIOS = [("udp", "scenarios/spindle/scenario_lockstep_udp.yaml"),
             ("pty", "scenarios/spindle/scenario_lockstep_pty.yaml")]
STEP_S = 1e-3
RATE = 1.0 / STEP_S


def rss_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return None


def status(url):
    base = url.split("?")[0].rstrip("/")
    with urllib.request.urlopen(base + "/api/status", timeout=5) as r:
        return json.load(r)


def follow_stream(url, stop):
    """A client on the event stream for the whole run; returns the bytes it read."""
    base = url.split("?")[0].rstrip("/")
    got = [0]

    def read():
        try:
            with urllib.request.urlopen(base + "/api/stream", timeout=30) as r:
                while not stop.is_set():
                    chunk = r.read1(65536) if hasattr(r, "read1") else r.read(4096)
                    if not chunk:
                        break
                    got[0] += len(chunk)
        except Exception:
            pass

    t = threading.Thread(target=read, daemon=True)
    t.start()
    return t, got


def soak(name, scenario, args):
    cadmus = os.path.join(args.build, "apps", "cadmus", "cadmus")
    log = os.path.join(args.out, f"soak_{name}.cadlog")
    env = dict(os.environ, CADMUS_CACHE_DIR=os.path.join(args.out, "plant-cache"))
    cmd = [cadmus, "run", os.path.join(ROOT, scenario), "--duration", str(args.duration),
           "--pace", "1", "--monitor", "--record", log, "--quiet"]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    url = None
    for line in p.stdout:
        m = re.match(r"monitor: (http://\S+)", line)
        if m:
            url = m.group(1)
        if line.startswith("running "):
            break
    stop = threading.Event()
    stream, streamed = follow_stream(url, stop) if url else (None, [0])
    samples = []  # (wall s, rss KiB, steps)
    start = time.monotonic()
    while p.poll() is None:
        time.sleep(args.sample)
        try:
            s = status(url)
            samples.append((time.monotonic() - start, rss_kib(p.pid), s["steps"], s["lost_records"]))
        except Exception:
            break  # the run is ending
    rest = p.stdout.read()
    p.wait()
    stop.set()
    summary = rest
    made = re.search(r"(\d+) steps of", summary)
    steps_made = int(made.group(1)) if made else -1

    # Memory: after the warm-up against the end.
    warm = max(60.0, 0.1 * args.duration) if args.duration >= 180 else args.duration / 3
    after = [s for s in samples if s[0] >= warm and s[1]]
    rss_warm = after[0][1] if after else None
    rss_end = after[-1][1] if after else None
    rss_max = max((s[1] for s in samples if s[1]), default=None)
    memory_ok = rss_warm is not None and rss_end - rss_warm <= 4096

    # Step rate per sampling interval (the first starts the controller and the plant).
    rates = [(b[2] - a[2]) / (b[0] - a[0]) for a, b in zip(samples[1:], samples[2:])]
    rate_ok = bool(rates) and min(rates) >= 0.9 * RATE

    # Records: the log read back in full, steps 0..N with none missing.
    csv = os.path.join(args.out, f"soak_{name}.csv")
    export = subprocess.run([cadmus, "export", log, "--format", "csv", "--out", csv,
                             "--variables", "omega"], capture_output=True, text=True)
    rows, gaps, expected_step = 0, 0, 0
    with open(csv) as f:
        next(f)
        for line in f:
            step = round(float(line.split(",", 1)[0]) / STEP_S)
            if step != expected_step:
                gaps += 1
            expected_step = step + 1
            rows += 1
    records_ok = (export.returncode == 0 and gaps == 0 and rows == steps_made + 1 and p.returncode == 0 and
                  steps_made == round(args.duration / STEP_S))
    return dict(name=name, exit=p.returncode, steps=steps_made, rows=rows, gaps=gaps,
                export=export.returncode, rss_warm=rss_warm, rss_end=rss_end, rss_max=rss_max,
                rate_min=min(rates) if rates else 0.0,
                rate_mean=sum(rates) / len(rates) if rates else 0.0,
                streamed=streamed[0], samples=len(samples),
                memory_ok=memory_ok, records_ok=records_ok, rate_ok=rate_ok,
                summary=summary.strip())


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--duration", type=float, default=3600.0, help="simulated (= wall) seconds per run")
    a.add_argument("--build", default=os.path.join(ROOT, "build"))
    a.add_argument("--out", default=None)
    a.add_argument("--sample", type=float, default=5.0, help="seconds between samples")
    args = a.parse_args()
    args.out = args.out or os.path.join(args.build, "soak")
    os.makedirs(args.out, exist_ok=True)
    results = [soak(name, scenario, args) for name, scenario in SCENARIOS]
    ok = lambda b: "ok" if b else "FAIL"
    print(f"\nsoak: {args.duration:g} s per run, lockstep paced at 1 kHz, monitor streaming, recording on")
    print("| link | steps | rows read back | gaps | RSS after warm-up (KiB) | RSS at end (KiB) | RSS max (KiB) "
          "| steps/s min | steps/s mean | memory | records | rate |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---|")
    for r in results:
        print(f"| {r['name']} | {r['steps']} | {r['rows']} | {r['gaps']} | {r['rss_warm']} | {r['rss_end']} "
              f"| {r['rss_max']} | {r['rate_min']:.1f} | {r['rate_mean']:.1f} | {ok(r['memory_ok'])} "
              f"| {ok(r['records_ok'])} | {ok(r['rate_ok'])} |")
    for r in results:
        if not (r["memory_ok"] and r["records_ok"] and r["rate_ok"]):
            print(f"\n{r['name']}: exit {r['exit']}, export exit {r['export']}, {r['samples']} samples, "
                  f"{r['streamed']} bytes streamed\n{r['summary']}")
    sys.exit(0 if all(r["memory_ok"] and r["records_ok"] and r["rate_ok"] for r in results) else 1)


if __name__ == "__main__":
    main()
