"""The latency figures of one real-time run, from the two programs' own JSON, for
bench/run_realtime.sh and bench/run_realtime_together.sh: Cadmus's --timing-json
(100 ns histogram bins, quantiles at the upper edge of their bin) and cyclictest's
--json (1 us bins, read the same way)."""
import json


def cadmus(path):
    """status, count, p50/p99/p999/max in us, overruns, skipped periods, compute p99.9."""
    with open(path) as f:
        d = json.load(f)
    lat = d["latency"]
    return {"status": d["status"], "count": lat["count"], "p50": lat["p50_ns"] / 1e3,
            "p99": lat["p99_ns"] / 1e3, "p999": lat["p999_ns"] / 1e3, "max": lat["max_ns"] / 1e3,
            "overruns": d["overruns"], "skipped": d["missed_periods"],
            "compute_p999": d["compute"]["p999_ns"] / 1e3}


def cyclictest(path, period_us):
    """count, p50/p99/p999/max in us (the upper edge, v + 1 us, of the bin holding each
    quantile; its max when the quantile overflowed), and `late`: wake-ups a period or
    more after the deadline, overflows included."""
    with open(path) as f:
        t = json.load(f)["thread"]["0"]
    hist = sorted((int(k), v) for k, v in t["histogram"].items())
    n = t["cycles"]

    def q(p):
        seen = 0
        for us, count in hist:
            seen += count
            if seen >= p * n:
                return us + 1.0
        return float(t["max"])  # in the overflow beyond the histogram

    late = n - sum(count for us, count in hist if us < period_us)
    return {"count": n, "p50": q(0.5), "p99": q(0.99), "p999": q(0.999), "max": float(t["max"]),
            "late": late}
