#!/usr/bin/env python3
"""The per-call overhead of observe() through the Python module (docs/python.md).

Times, with the module built (PYTHONPATH=build/release/python):
  * observe((x, y, phi)) one call at a time, on observations of
    B:A.v0-B0.e5 (A.v0 sliding down the hole's left wall of an actual
    geometry inside the tolerances), resetting when the list wraps around as
    bench_online's BM_observe_typeB_default does;
  * the same with a NaN configuration (invalid_input: the estimator returns
    at once, so this is the binding's cost alone);
  * observe(array of shape (n, 3)) per step, for n = 1, 10, 100, 1000, 10000.
Each figure is the median over --repeat repetitions of CPU ns per call (or
per step): process time, like Google Benchmark's CPU time, so that on a
shared machine preemption is left out. Compare with `bench_online --benchmark_filter=BM_observe_typeB_default`
run on the same core (`taskset -c 1` both).
"""
import argparse
import math
import statistics
import time

import numpy as np

import gur

LABEL = "B:A.v0-B0.e5"


def observations(n, seed=1):
    # The actual left wall: 0.02 right of the nominal x = -5.2, turned by 1e-4 rad.
    rng = np.random.default_rng(seed)
    phi = rng.uniform(-0.05, 0.0, n)
    y_vertex = rng.uniform(-14.0, -1.0, n)
    x_vertex = -5.2 + 0.02 + 1e-4 * y_vertex
    # A.v0 = (-5, 0) in {T}: its position is (x - 5 cos(phi), y - 5 sin(phi)).
    x = x_vertex + 5.0 * np.cos(phi)
    y = y_vertex + 5.0 * np.sin(phi)
    return np.stack([x, y, phi], axis=1)


def per_call(est, cs, calls):
    tuples = [tuple(map(float, c)) for c in cs]
    n = len(tuples)
    observe, reset = est.observe, est.reset
    t0 = time.process_time_ns()
    i = 0
    for _ in range(calls):
        observe(tuples[i])
        i += 1
        if i == n:
            i = 0
            reset()
    return (time.process_time_ns() - t0) / calls


def loop_alone(cs, calls):
    """The loop of per_call() with a no-op in place of observe (subtracted)."""
    tuples = [tuple(map(float, c)) for c in cs]
    n = len(tuples)
    observe = id
    t0 = time.process_time_ns()
    i = 0
    for _ in range(calls):
        observe(tuples[i])
        i += 1
        if i == n:
            i = 0
    return (time.process_time_ns() - t0) / calls


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--calls", type=int, default=200_000)
    ap.add_argument("--repeat", type=int, default=7)
    a = ap.parse_args()
    est = gur.ContactEstimator(None, LABEL)
    cs = observations(1000)
    batch = est.observe(cs)
    accepted = sum(1 for k in batch["status"] if gur.STATUS_NAMES[k] == "ok")
    est.reset()
    rows = []
    rows.append(("observe((x, y, phi)), one call", statistics.median(
        per_call(est, cs, a.calls) for _ in range(a.repeat))))
    # A NaN is refused first thing (invalid_input) and changes nothing: no reset.
    nan = np.array([[math.nan, 0.0, 0.0]] * 1000)
    rows.append(("observe((nan, 0, 0)), one call (binding only)", statistics.median(
        per_call(est, nan, a.calls) for _ in range(a.repeat))))
    rows.append(("the timing loop alone (id() in place of observe)", statistics.median(
        loop_alone(cs, a.calls) for _ in range(a.repeat))))
    for n in (1, 10, 100, 1000, 10000):
        block = observations(n, seed=2)
        times = []
        for _ in range(a.repeat):
            reps = max(1, a.calls // n // 4)
            t0 = time.process_time_ns()
            for _ in range(reps):
                est.reset()
                est.observe(block)
            times.append((time.process_time_ns() - t0) / (reps * n))
        rows.append((f"observe(array of shape ({n}, 3)), per step", statistics.median(times)))
    print(f"gur {gur.__version__}: {LABEL}, {accepted} of {len(cs)} observations accepted")
    for name, ns in rows:
        print(f"  {name:<48} {ns:9.1f} ns")


if __name__ == "__main__":
    main()
