#!/usr/bin/env python3
"""How the cell partition's cost grows with the static polygon's size.

Generates the peg-in-hole task with a static block of n vertices (n = 10,
20, 40, 100 by default): the block of examples/peg-in-hole.json with its
bottom edge (y = -20, far below the hole) replaced by a sawtooth comb of
n - 8 extra vertices alternating between y = -20 and y = -21 (every second
one a convex tooth tip, the others reflex valleys). The hole and the peg are
unchanged, so n grows the number of B-features only.

Runs `gur partition FILE` (exact; its own header line gives the exact
partition's counts and seconds) and `gur partition FILE --float --json`
(the float partition's stats) on each and prints one row per n:

  n  exact_s  exact_pot  exact_polys  exact_roots  exact_slices  float_s
     float_pot  float_polys  float_roots  float_slices

  partition_scaling.py --gur build/release/gur [--sizes 10,20,40,100]
                       [--out DIR] [--max-seconds S] [--float-only]
                       [--write-tasks-only]

Wall seconds are those of this machine (shared: repeat for a median).
Standard library only.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time

PEG = [[-5, 0], [5, 0], [5, 40], [-5, 40]]
HOLE_TOP = [[30, 0], [5.2, 0], [5.2, -15], [-5.2, -15], [-5.2, 0], [-30, 0]]


def comb_task(n):
    """The peg against an n-vertex block (n >= 8)."""
    if n < 8:
        raise ValueError("n >= 8")
    extra = n - 8
    bottom = [[-30, -20]]
    for i in range(extra):
        x = -30 + 60 * (i + 1) / (extra + 1)
        bottom.append([round(x, 6), -21 if i % 2 == 0 else -20])
    bottom.append([30, -20])
    verts = bottom + HOLE_TOP
    assert len(verts) == n
    return {
        "format": "gur-task/1",
        "name": f"peg-comb-{n}",
        "units": "mm",
        "moving": {"vertices": PEG, "eps": 0.05, "eps_t": 0.01},
        "static": [{"vertices": verts, "eps": 0.05, "eps_t": 0.01}],
    }


def run(cmd, timeout):
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, time.monotonic() - t0, ""
    return p, time.monotonic() - t0, p.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--gur", default="build/release/gur")
    ap.add_argument("--sizes", default="10,20,40,100")
    ap.add_argument("--out", default="build/partition-scaling")
    ap.add_argument("--max-seconds", type=float, default=600.0,
                    help="passed to gur partition --max-seconds")
    ap.add_argument("--float-only", action="store_true")
    ap.add_argument("--write-tasks-only", action="store_true")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    sizes = [int(s) for s in a.sizes.split(",")]
    files = {}
    for n in sizes:
        f = os.path.join(a.out, f"peg-comb-{n}.json")
        with open(f, "w") as fh:
            json.dump(comb_task(n), fh, indent=1)
        files[n] = f
    if a.write_tasks_only:
        print("\n".join(files.values()))
        return 0
    ms = ["--max-seconds", repr(a.max_seconds)]
    print("n\texact_s\tpot\tpolys\troots\tslices\tfloat_s\tpot\tpolys\troots\tslices")
    for n in sizes:
        row = [str(n)]
        if a.float_only:
            row += ["-"] * 5
        else:
            p, wall, out = run([a.gur, "partition", files[n]] + ms, a.max_seconds + 60)
            m = re.search(
                r"exact partition: \d+ critical orientations, \d+ C-items \((\d+) potential "
                r"candidate contacts, (\d+) event polynomials, (\d+) candidate roots, (\d+) "
                r"exact slices, ([0-9.]+) s\)", out)
            if m:
                row += [m.group(5), m.group(1), m.group(2), m.group(3), m.group(4)]
            else:
                why = "timeout" if p is None else f"exit {p.returncode}"
                row += [f">{wall:.0f} ({why})", "-", "-", "-", "-"]
        p, wall, out = run([a.gur, "partition", files[n], "--float", "--json"] + ms,
                           a.max_seconds + 60)
        if p is not None and p.returncode == 0:
            s = json.loads(out)["partition"]["float"]["stats"]
            row += [f"{s['seconds']:.3f}", str(s["potential_candidates"]),
                    str(s["event_polynomials"]), str(s["roots"]), str(s["slices"])]
        else:
            why = "timeout" if p is None else f"exit {p.returncode}"
            row += [f">{wall:.0f} ({why})", "-", "-", "-", "-"]
        print("\t".join(row), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
