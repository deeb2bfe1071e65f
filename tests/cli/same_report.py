#!/usr/bin/env python3
"""Whether gur certify reports are the same apart from their timing.

  same_report.py [--ignore-shards] A.json B.json
      the JSON reports (--report) A and B are equal once their "timing"
      objects are dropped (and, with --ignore-shards, shard_count and
      shards: a merged report against a one-process run's).

  same_report.py --jobs GUR WORKDIR JOBS,JOBS,... -- ARGS...
      runs `GUR certify ARGS --jobs J --report WORKDIR/jobs-J.json --out
      WORKDIR/out-J` for every J and checks that the exit codes, the JSON
      reports, the text outputs (but for their time: lines) and the
      reproducers written to --out are the same for every J.

Exit 0 when they are, 1 (with the first difference) when not, 2 on bad use.
Standard library only.
"""
import json
import os
import subprocess
import sys


def strip(x, ignore_shards):
    if isinstance(x, dict):
        return {k: strip(v, ignore_shards) for k, v in x.items()
                if k != "timing" and not (ignore_shards and k in ("shard_count", "shards"))}
    if isinstance(x, list):
        return [strip(v, ignore_shards) for v in x]
    return x


def first_difference(a, b, path="$"):
    if type(a) is not type(b):
        return f"{path}: {a!r} against {b!r}"
    if isinstance(a, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                return f"{path}.{k}: only in {'the first' if k in a else 'the second'}"
            d = first_difference(a[k], b[k], f"{path}.{k}")
            if d:
                return d
        return None
    if isinstance(a, list):
        if len(a) != len(b):
            return f"{path}: {len(a)} elements against {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            d = first_difference(x, y, f"{path}[{i}]")
            if d:
                return d
        return None
    return None if a == b else f"{path}: {a!r} against {b!r}"


def compare_files(a, b, ignore_shards):
    with open(a) as f:
        ja = strip(json.load(f), ignore_shards)
    with open(b) as f:
        jb = strip(json.load(f), ignore_shards)
    return first_difference(ja, jb)


def tree(root):
    files = {}
    for d, _, names in os.walk(root):
        for n in names:
            p = os.path.join(d, n)
            with open(p, "rb") as f:
                files[os.path.relpath(p, root)] = f.read()
    return files


def jobs_mode(gur, work, jobs, args):
    os.makedirs(work, exist_ok=True)
    runs = []
    for j in jobs:
        report = os.path.join(work, f"jobs-{j}.json")
        out = os.path.join(work, f"out-{j}")
        cmd = [gur, "certify", *args, "--jobs", str(j), "--report", report, "--out", out]
        p = subprocess.run(cmd, capture_output=True, text=True)
        text = "".join(l for l in p.stdout.splitlines(keepends=True)
                       if not l.startswith(("time:", "slice time:")))
        runs.append((j, p.returncode, report, text, tree(out) if os.path.isdir(out) else {}))
        print(f"--jobs {j}: exit {p.returncode}; {p.stderr.strip().splitlines()[-1:]}")
    j0, rc0, rep0, text0, out0 = runs[0]
    for j, rc, rep, text, out in runs[1:]:
        if rc != rc0:
            return f"exit {rc} with --jobs {j}, {rc0} with --jobs {j0}"
        d = compare_files(rep0, rep, False)
        if d:
            return f"the reports of --jobs {j0} and --jobs {j} differ at {d}"
        if text != text0:
            return f"the text outputs of --jobs {j0} and --jobs {j} differ"
        if out != out0:
            return f"the reproducers of --jobs {j0} and --jobs {j} differ"
    return None


def main(argv):
    if len(argv) >= 5 and argv[0] == "--jobs" and argv[4] == "--":
        d = jobs_mode(argv[1], argv[2], [int(j) for j in argv[3].split(",")], argv[5:])
    elif len(argv) in (2, 3) and (len(argv) == 2 or argv[0] == "--ignore-shards"):
        d = compare_files(argv[-2], argv[-1], len(argv) == 3)
    else:
        print(__doc__, file=sys.stderr)
        return 2
    if d:
        print(f"same_report.py: {d}", file=sys.stderr)
        return 1
    print("same_report.py: the same but for the timing")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
