#!/usr/bin/env python3
"""The benchmark table: median and worst time per operation, and float/exact.

Runs the benchmark programs with --benchmark_format=json (or reads JSON
files saved from them) and prints one row per operation:

    operation   median   worst   worst/median   exact median   float/exact

`median` and `worst` are the median and the maximum over the repetitions
of the time per iteration (Google Benchmark's aggregates; each program sets
its repetitions). `float/exact` divides the float operation's median by its
exact twin's from the same run: a twin is named BM_exact_<x> (or
BM_cgal_<x>) for the float BM_<x> (or BM_float_<x>). Throughputs
(items_per_second, e.g. certified cases per second) are listed after the
table, and the speed targets are checked at the end. Last, the
float C-slice against CGAL's minkowski_sum_2 (bench_slice): per input,
how many times faster BM_FloatSlice_<x> (the full slice) and
BM_FloatSliceBoundary_<x> (C_contact alone, as CGAL computes only the
boundary) are than BM_CgalMinkowski_ReducedConvolution_<x>, and the
100x target on the default task at phi = 0.05.

  report.py --build build/release            runs bench_online, bench_exact_online
                                             and bench_slice (those built), pinned
                                             with taskset -c 1 when available
  report.py --json a.json b.json             reads saved outputs instead
  --time cpu|real                            which clock (default cpu: on a shared
                                             machine it leaves out preemption)
  --save DIR                                 keeps the JSON of a run

Standard library only.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

PROGRAMS = ["bench_online", "bench_exact_online", "bench_slice"]
UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}

# (operation, limit in ns, what) — the targets of docs/estimator.md, "Speed".
TARGETS = [
    ("BM_observe_typeB_default", 50.0, "observe() type-B ≤ 50 ns (speed target)"),
    ("BM_observe_typeA_default", 50.0, "observe() type-A ≤ 50 ns (speed target)"),
    ("BM_observe_typeB_default", 100.0, "observe() type-B ≤ 100 ns (first target)"),
    ("BM_observe_typeA_default", 100.0, "observe() type-A ≤ 100 ns (first target)"),
    ("BM_modified_cedge_and_vt", 30.0, "modified C-edge + v_t ≤ 30 ns (speed target)"),
]


def run_program(path, cpu, extra):
    cmd = [path, "--benchmark_format=json"] + extra
    if cpu is not None and shutil.which("taskset"):
        cmd = ["taskset", "-c", str(cpu)] + cmd
    print(f"running: {' '.join(cmd)}", file=sys.stderr)
    out = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if out.returncode != 0:
        raise RuntimeError(f"{path} failed ({out.returncode}):\n{out.stderr[-2000:]}")
    return json.loads(out.stdout)


def base_name(run_name):
    return run_name.split("/")[0]


def collect(docs, clock):
    """{operation: {median, max, items_per_second, counters}} in ns."""
    ops = {}
    key = "cpu_time" if clock == "cpu" else "real_time"
    for doc in docs:
        for b in doc.get("benchmarks", []):
            name = base_name(b.get("run_name", b["name"]))
            agg = b.get("aggregate_name")
            entry = ops.setdefault(name, {"counters": {}})
            scale = UNIT_NS.get(b.get("time_unit", "ns"), 1.0)
            if agg in ("median", "max", "min", "mean"):
                entry[agg] = b[key] * scale
                if agg == "median" and "items_per_second" in b:
                    entry["items_per_second"] = b["items_per_second"]
                if agg == "median":
                    for k in ("p50_ns", "p99_ns", "max_ns"):
                        if k in b:
                            entry["counters"][k] = b[k]
            elif agg is None and b.get("run_type") == "iteration":
                # A benchmark without repetitions: one run is both.
                entry.setdefault("median", b[key] * scale)
                entry.setdefault("max", b[key] * scale)
                if "items_per_second" in b:
                    entry.setdefault("items_per_second", b["items_per_second"])
    return {k: v for k, v in ops.items() if "median" in v}


def twin_of(name, ops):
    """The float operation an exact/CGAL benchmark is the twin of."""
    for prefix in ("BM_exact_", "BM_cgal_"):
        if name.startswith(prefix):
            rest = name[len(prefix):]
            for cand in ("BM_" + rest, "BM_float_" + rest):
                if cand in ops:
                    return cand
    return None


def fmt(ns):
    if ns is None:
        return "-"
    if ns < 1e3:
        return f"{ns:.1f} ns"
    if ns < 1e6:
        return f"{ns / 1e3:.2f} us"
    if ns < 1e9:
        return f"{ns / 1e6:.2f} ms"
    return f"{ns / 1e9:.2f} s"


def table(ops, context):
    twins = {}
    for name in ops:
        t = twin_of(name, ops)
        if t:
            twins.setdefault(t, []).append(name)
    rows = []
    for name in sorted(ops):
        if twin_of(name, ops):
            continue  # printed beside its float twin
        e = ops[name]
        ref = twins.get(name, [])
        if ref:
            for r in ref:
                x = ops[r]
                rows.append((name, e, r, x))
        else:
            rows.append((name, e, None, None))
    # Exact-only operations without a float twin.
    for name in sorted(ops):
        if name.startswith(("BM_exact_", "BM_cgal_")) and not twin_of(name, ops):
            rows.append((name, ops[name], None, None))

    w = max([len(r[0]) for r in rows] + [9])
    print(f"machine: {context}")
    header = (f"{'operation':<{w}}  {'median':>10}  {'worst':>10}  {'worst/med':>9}  "
              f"{'reference':<30} {'ref median':>10}  {'float/ref':>10}")
    print(header)
    print("-" * len(header))
    for name, e, ref, x in rows:
        med, worst = e.get("median"), e.get("max")
        spread = f"{worst / med:.2f}" if med and worst else "-"
        if ref:
            ratio = med / x["median"] if x.get("median") else None
            ratio_s = f"{ratio:.2e}" if ratio is not None else "-"
            print(f"{name:<{w}}  {fmt(med):>10}  {fmt(worst):>10}  {spread:>9}  "
                  f"{ref:<30} {fmt(x.get('median')):>10}  {ratio_s:>10}")
        else:
            print(f"{name:<{w}}  {fmt(med):>10}  {fmt(worst):>10}  {spread:>9}")

    thr = [(n, e["items_per_second"]) for n, e in sorted(ops.items()) if "items_per_second" in e]
    if thr:
        print()
        print("throughput (median, items per second):")
        for n, v in thr:
            print(f"  {n:<{w}}  {v:,.1f}/s")
    lat = [(n, e["counters"]) for n, e in sorted(ops.items()) if e["counters"]]
    if lat:
        print()
        print("per-call latency (steady_clock around each call; median run):")
        for n, c in lat:
            print(f"  {n:<{w}}  p50 {fmt(c.get('p50_ns'))}  p99 {fmt(c.get('p99_ns'))}  "
                  f"max {fmt(c.get('max_ns'))}")


SLICE_REF = "BM_CgalMinkowski_ReducedConvolution_"
SLICE_TARGET = ("Peg_Phi005", 100.0)  # the default task's slice, >= 100x CGAL (docs/cell-partition.md §8.3)


def slice_ratios(ops):
    """CGAL's minkowski_sum_2 (reduced convolution) over the float slice on the
    same input, for the full slice (BM_FloatSlice_*) and for its boundary
    alone (BM_FloatSliceBoundary_*, the like-for-like figure: CGAL computes
    the boundary only). Returns the number of missed targets."""
    cases = sorted(n[len(SLICE_REF):] for n in ops if n.startswith(SLICE_REF))
    if not cases:
        return 0
    print()
    print("float C-slice against CGAL's minkowski_sum_2 (reduced convolution), medians:")
    w = max(len(c) for c in cases)
    missed = 0
    for case in cases:
        ref = ops[SLICE_REF + case]["median"]
        parts = []
        for label, name in (("full", "BM_FloatSlice_" + case),
                            ("boundary", "BM_FloatSliceBoundary_" + case)):
            e = ops.get(name)
            if e and e.get("median"):
                parts.append(f"{label} {fmt(e['median'])} ({ref / e['median']:.1f}x faster)")
        print(f"  {case:<{w}}  CGAL {fmt(ref):>10}  " + "; ".join(parts))
        if case == SLICE_TARGET[0]:
            e = ops.get("BM_FloatSlice_" + case)
            if e and e.get("median"):
                speedup = ref / e["median"]
                ok = speedup >= SLICE_TARGET[1]
                missed += not ok
                verdict = "met" if ok else f"missed by {SLICE_TARGET[1] / speedup:.1f}x"
                print(f"  target: the full slice >= {SLICE_TARGET[1]:.0f}x faster than CGAL "
                      f"(speed target): {speedup:.1f}x, {verdict}")
    return missed


def targets(ops):
    print()
    print("targets (median; worst within 3x the median):")
    missed = 0
    for name, limit, what in TARGETS:
        e = ops.get(name)
        if not e:
            continue
        med, worst = e["median"], e.get("max", e["median"])
        ok = med <= limit
        spread_ok = worst <= 3.0 * med
        missed += not ok
        verdict = "met" if ok else f"missed by {med / limit:.1f}x"
        print(f"  {what:<42} median {fmt(med):>10}: {verdict}; "
              f"worst/median {worst / med:.2f} ({'ok' if spread_ok else 'over 3x'})")
    return missed


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--build", help="a build directory with benchmarks/bench_*")
    src.add_argument("--json", nargs="+", help="saved --benchmark_format=json outputs")
    ap.add_argument("--cpu", type=int, default=1, help="taskset core (-1: do not pin)")
    ap.add_argument("--time", choices=["cpu", "real"], default="cpu")
    ap.add_argument("--save", default="", help="a directory to keep the JSON outputs in")
    ap.add_argument("--filter", default="", help="passed as --benchmark_filter")
    args = ap.parse_args()

    docs = []
    if args.json:
        for path in args.json:
            with open(path, encoding="utf-8") as f:
                docs.append(json.load(f))
    else:
        extra = [f"--benchmark_filter={args.filter}"] if args.filter else []
        found = False
        for prog in PROGRAMS:
            path = os.path.join(args.build, "benchmarks", prog)
            if not os.access(path, os.X_OK):
                print(f"note: {path} not built: skipped", file=sys.stderr)
                continue
            found = True
            doc = run_program(path, None if args.cpu < 0 else args.cpu, extra)
            docs.append(doc)
            if args.save:
                os.makedirs(args.save, exist_ok=True)
                with open(os.path.join(args.save, prog + ".json"), "w", encoding="utf-8") as f:
                    json.dump(doc, f, indent=1)
        if not found:
            print(f"report.py: no benchmark program in {args.build}/benchmarks", file=sys.stderr)
            return 2
    ctx = docs[0].get("context", {}) if docs else {}
    context = (f"{ctx.get('host_name', '?')}, {ctx.get('num_cpus', '?')} CPUs at "
               f"{ctx.get('mhz_per_cpu', '?')} MHz, {ctx.get('library_build_type', '?')} "
               f"benchmark library, {args.time} time")
    ops = collect(docs, args.time)
    if not ops:
        print("report.py: no benchmark results", file=sys.stderr)
        return 2
    table(ops, context)
    targets(ops)
    slice_ratios(ops)
    return 0


if __name__ == "__main__":
    sys.exit(main())
