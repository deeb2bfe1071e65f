#!/usr/bin/env python3
"""Instructions per call of the on-line hot path, counted by callgrind.

Seconds are not repeatable on a shared machine; instruction counts are.
This script runs benchmarks/callgrind_driver (a fixed workload, one
operation per run) under

    valgrind --tool=callgrind --toggle-collect=<the operation's function>

so that only the instructions executed inside the counted function are
collected, divides by the number of calls the driver reports, prints one
line per operation, and compares the counts with a committed baseline
(benchmarks/baseline/callgrind.json), which records the machine it was taken
on (CPU model and the ISA extensions glibc's ifuncs select on, glibc,
compiler and flags: libm's instruction counts depend on all of them).

  callgrind.py --driver build/release/benchmarks/callgrind_driver
      counts and compares; exit 1 when an operation exceeds its baseline
      by more than the tolerance (default 2 %), 0 otherwise
  callgrind.py --driver ... --write-baseline
      (re)writes the baseline from this run
  callgrind.py --driver ... --profile observe_typeB [--inclusive]
      also prints callgrind's per-function breakdown (self cost, or with
      --inclusive each function with what it calls) of one operation:
      where the instructions go
  --ctest: as the default, but exit 77 (CTest's "skipped") instead of
      comparing when valgrind is missing or the machine, compiler or build
      type differs from the baseline's (the counts would not be comparable).

Standard library only.
"""

import argparse
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_BASELINE = os.path.join(HERE, "baseline", "callgrind.json")
DEFAULT_TOLERANCE = 0.02
SKIP = 77


def cpu_model():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def cpu_isa():
    """The instruction-set extensions glibc's libm dispatches on (ifunc)."""
    wanted = ("avx", "avx2", "fma", "avx512f", "sse4_1", "sse4_2")
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("flags"):
                    have = set(line.split(":", 1)[1].split())
                    return " ".join(w for w in wanted if w in have)
    except OSError:
        pass
    return "unknown"


def glibc_version():
    try:
        return os.confstr("CS_GNU_LIBC_VERSION") or "unknown"
    except (ValueError, OSError):
        return "unknown"


def valgrind_version(valgrind):
    out = subprocess.run([valgrind, "--version"], capture_output=True, text=True, check=False)
    return out.stdout.strip()


def driver_info(driver):
    """The driver's build facts and its operations."""
    out = subprocess.run([driver, "--info"], capture_output=True, text=True, check=True).stdout
    info = dict(line.split("=", 1) for line in out.splitlines() if "=" in line)
    ops = []
    out = subprocess.run([driver, "--list"], capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        name, counted, what = line.split(" ", 2)
        ops.append({"name": name, "counted": counted, "what": what})
    return info, ops


def machine(driver, valgrind):
    info, _ = driver_info(driver)
    return {
        "cpu": cpu_model(),
        "isa": cpu_isa(),
        "glibc": glibc_version(),
        "compiler": info.get("compiler", "unknown"),
        "flags": info.get("flags", "unknown"),
        "build_type": info.get("build_type", "unknown"),
        "valgrind": valgrind_version(valgrind) if valgrind else "none",
    }


def totals(path):
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = re.match(r"^(?:totals|summary):\s+(\d+)", line)
            if m:
                return int(m.group(1))
    raise RuntimeError(f"{path}: no totals line")


def count(driver, valgrind, op, keep=None):
    """Instructions per call of one operation (and the callgrind file)."""
    with tempfile.TemporaryDirectory() as tmp:
        out_file = os.path.join(tmp, "callgrind.out")
        cmd = [
            valgrind,
            "--tool=callgrind",
            f"--toggle-collect={op['counted']}",
            f"--callgrind-out-file={out_file}",
            driver,
            op["name"],
        ]
        run = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if run.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed:\n{run.stderr}")
        m = re.search(r"calls=(\d+)", run.stdout)
        if not m:
            raise RuntimeError(f"{op['name']}: the driver did not report its calls")
        calls = int(m.group(1))
        ir = totals(out_file)
        if keep:
            shutil.copy(out_file, keep)
        return ir / calls, calls, ir


def profile(path, top, inclusive=False):
    annotate = shutil.which("callgrind_annotate")
    if not annotate:
        print("(callgrind_annotate not found: no per-function breakdown)")
        return
    out = subprocess.run(
        [annotate, f"--inclusive={'yes' if inclusive else 'no'}", "--threshold=99", path],
        capture_output=True,
        text=True,
        check=False,
    ).stdout
    rows = []
    for line in out.splitlines():
        m = re.match(r"^\s*([\d,]+)\s+\(\s*([\d.]+)%\)\s+(.*)$", line)
        if m and "PROGRAM TOTALS" not in line:
            name = m.group(3)
            name = re.sub(r"\s*\[[^\]]*\]\s*$", "", name)  # the object file
            name = re.sub(r"^\S*?:(?=[^:])", "", name, count=1)  # the source file
            pct = float(m.group(2))
            if inclusive and pct >= 100.0:
                continue  # the counted function and the driver's frames around it
            rows.append((int(m.group(1).replace(",", "")), pct, name))
    return rows[:top]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--driver", required=True, help="the callgrind_driver executable")
    ap.add_argument("--baseline", default=DEFAULT_BASELINE)
    ap.add_argument("--tolerance", type=float, default=DEFAULT_TOLERANCE,
                    help="allowed relative increase over the baseline (default 0.02)")
    ap.add_argument("--write-baseline", action="store_true")
    ap.add_argument("--ctest", action="store_true",
                    help="skip (exit 77) when the counts are not comparable with the baseline")
    ap.add_argument("--only", default="", help="comma-separated operations (default: all)")
    ap.add_argument("--profile", default="", help="an operation to break down per function")
    ap.add_argument("--inclusive", action="store_true",
                    help="with --profile: each function's cost with what it calls")
    ap.add_argument("--top", type=int, default=25)
    ap.add_argument("--json", default="", help="also write this run's counts to this file")
    args = ap.parse_args()

    valgrind = shutil.which("valgrind")
    if not valgrind:
        print("callgrind.py: valgrind is not installed")
        return SKIP if args.ctest else 2
    if not os.access(args.driver, os.X_OK):
        print(f"callgrind.py: {args.driver} is not an executable")
        return 2

    here = machine(args.driver, valgrind)
    _, ops = driver_info(args.driver)
    if args.only:
        wanted = set(args.only.split(","))
        unknown = wanted - {o["name"] for o in ops}
        if unknown:
            print(f"callgrind.py: unknown operation(s): {', '.join(sorted(unknown))}")
            return 2
        ops = [o for o in ops if o["name"] in wanted]

    base = None
    if not args.write_baseline and os.path.exists(args.baseline):
        with open(args.baseline, encoding="utf-8") as f:
            base = json.load(f)
    comparable = True
    if base is not None:
        for key in ("cpu", "isa", "glibc", "compiler", "flags", "build_type"):
            if base["machine"].get(key) != here[key]:
                print(f"note: {key} differs from the baseline's: "
                      f"{here[key]!r} here, {base['machine'].get(key)!r} there")
                comparable = False
    if args.ctest and (base is None or not comparable):
        print("callgrind.py: counts not comparable with the baseline here: skipped")
        return SKIP
    if here["build_type"] != "Release":
        print(f"note: the driver is a {here['build_type']} build; the baseline is Release")

    print(f"machine: {here['cpu']}; {here['glibc']}; {here['compiler']}")
    print(f"flags:   {here['flags']}")
    print()
    header = f"{'operation':<16} {'instr/call':>11} {'baseline':>11} {'change':>8}  what"
    print(header)
    print("-" * len(header))
    results = {}
    failed = []
    prof_file = None
    for op in ops:
        keep = None
        if op["name"] == args.profile:
            prof_file = tempfile.NamedTemporaryFile(suffix=".callgrind", delete=False).name
            keep = prof_file
        per_call, calls, ir = count(args.driver, valgrind, op, keep)
        results[op["name"]] = {"instructions_per_call": round(per_call, 1), "calls": calls,
                               "instructions": ir, "what": op["what"]}
        b = None
        if base is not None:
            b = base["operations"].get(op["name"], {}).get("instructions_per_call")
        if b:
            change = per_call / b - 1.0
            mark = ""
            if change > args.tolerance:
                mark = "  FAIL"
                failed.append(op["name"])
            print(f"{op['name']:<16} {per_call:>11.1f} {b:>11.1f} {100 * change:>+7.1f}%  "
                  f"{op['what']}{mark}")
        else:
            print(f"{op['name']:<16} {per_call:>11.1f} {'-':>11} {'':>8}  {op['what']}")

    if prof_file:
        rows = profile(prof_file, args.top, args.inclusive)
        if rows:
            calls = results[args.profile]["calls"]
            kind = "inclusive" if args.inclusive else "self"
            print()
            print(f"where {args.profile}'s instructions go ({kind} cost per call, top {args.top}):")
            for ir, pct, name in rows:
                print(f"  {ir / calls:>9.1f} {pct:>6.2f}%  {name}")
        os.unlink(prof_file)

    record = {
        "machine": here,
        "tolerance": args.tolerance,
        "operations": results,
        "note": "instructions per call executed inside the counted function of "
                "benchmarks/callgrind_driver (valgrind --tool=callgrind --toggle-collect); "
                "regenerate with benchmarks/callgrind.py --write-baseline",
    }
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(record, f, indent=2)
            f.write("\n")
    if args.write_baseline:
        os.makedirs(os.path.dirname(args.baseline), exist_ok=True)
        with open(args.baseline, "w", encoding="utf-8") as f:
            json.dump(record, f, indent=2)
            f.write("\n")
        print(f"\nbaseline written: {args.baseline}")
        return 0
    if failed:
        print(f"\nFAILED: {', '.join(failed)} above the baseline by more than "
              f"{100 * args.tolerance:.1f} %")
        return 1
    if base is not None:
        print(f"\nall operations within {100 * args.tolerance:.1f} % of the baseline")
    return 0


if __name__ == "__main__":
    sys.exit(main())
