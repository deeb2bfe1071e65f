# No reference cycles and no leaks: 10^5 calls of each kind, with the
# garbage collector off, leave no cyclic garbage (gc.collect() finds
# nothing) and neither Python's allocations (tracemalloc) nor the process's
# resident size grow beyond a small, fixed allowance.
import gc
import os
import sys
import tracemalloc

import numpy as np
import pytest

import gur

CALLS = 100_000
LABEL = "B:A.v0-B0.e5"


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def run_without_growth(fn, calls=CALLS, python_allowance=64 * 1024, rss_allowance=4 << 20):
    """fn() `calls` times after a warm-up; returns nothing, asserts no growth."""
    for _ in range(100):
        fn()
    gc.collect()
    gc.disable()
    try:
        tracemalloc.start()
        before = tracemalloc.take_snapshot()
        rss0 = rss_bytes()
        for _ in range(calls):
            fn()
        rss1 = rss_bytes()
        after = tracemalloc.take_snapshot()
        tracemalloc.stop()
        cyclic = gc.collect()
    finally:
        gc.enable()
    grown = sum(s.size_diff for s in after.compare_to(before, "filename"))
    assert cyclic == 0, f"{cyclic} objects were only reachable through reference cycles"
    assert grown < python_allowance, f"Python allocations grew by {grown} bytes over {calls} calls"
    assert rss1 - rss0 < rss_allowance, f"resident size grew by {rss1 - rss0} bytes over {calls} calls"


def test_observe_one_configuration_leaks_nothing():
    est = gur.ContactEstimator(None, LABEL)
    c = (-0.23, -5.0, 0.0)
    counts = [sys.getrefcount(s) for s in gur.STATUS_NAMES]
    run_without_growth(lambda: est.observe(c))
    arr = np.array(c)
    run_without_growth(lambda: est.observe(arr))
    # The status strings are shared: each call returns a new reference and
    # takes none away.
    assert [sys.getrefcount(s) for s in gur.STATUS_NAMES] == counts


def test_reading_the_state_leaks_nothing():
    est = gur.ContactEstimator(None, LABEL)
    est.observe((-0.23, -5.0, 0.0))

    def read():
        return (est.beta_range, est.beta_e, est.vertex_estimate, est.vertex_estimate_T, est.d_f,
                est.beta_set, est.last_observation)

    run_without_growth(read)


def test_the_batch_leaks_nothing():
    est = gur.ContactEstimator(None, LABEL)
    cs = np.tile(np.array([[-0.23, -5.0, 0.0], [3.0, -7.0, 0.0]]), (5, 1))
    run_without_growth(lambda: est.observe(cs), calls=CALLS // 10)


def test_building_estimators_and_raising_task_errors_leaks_nothing():
    task = gur.default_task()

    def build():
        gur.ContactEstimator(task, LABEL, sensing=(1e-3, 1e-5))
        try:
            gur.ContactEstimator(task, "B:A.v0-B0")
        except gur.TaskError:
            pass

    run_without_growth(build, calls=CALLS // 10)


def test_tasks_leak_nothing():
    d = gur.default_task().to_dict()
    run_without_growth(lambda: gur.Task(d), calls=CALLS // 10)


def test_identification_and_slices_leak_nothing():
    ident = gur.ContactIdentifier(None)
    run_without_growth(lambda: ident.identify((-0.23, -5.0, 0.0)), calls=CALLS // 10)
    s = gur.slice(None, 0.05)
    run_without_growth(lambda: (s.vertices, s.pieces, s.cells, s.cedges), calls=CALLS // 10)
