#!/usr/bin/env python3
"""The adversarial suite of the gur program (docs/limits.md).

Every case runs `gur` as an attacker or a careless user would and checks the
contract of every command: the exit code owed (0 success, 1 the command ran
and found a failure, 2 bad input with nothing computed), within a time
limit, with no signal, and with no NaN or infinity printed as a number on
standard output or standard error; some cases check more (the option named
in the message, a file left as it was). Cases are generated per family:

  options   every numeric option of every command with empty, signed,
            non-finite, overflowing, hexadecimal, octal and malformed values
  inputs    JSON and CSV readers: trailing bytes, NUL, unknown keys,
            repeated keys, overflowing magnitudes, oversized exact t,
            standard input read twice, CSV and JSON agreeing on numbers
  outputs   standard output full or closed, --svg and --report written
            whole or not at all, output paths checked before the work
  merge     crafted shard reports (wrapping counts, certified above checks,
            other campaigns, duplicate shards, garbage)
  scale     bounded work: huge counts, indents and digit strings refused
            at once; tasks at the ends of the accepted magnitude range
  angles    orientations reduced exactly: the exact and float slices agree
            at phi = 1e10, 1e300 and next to multiples of pi/2

Usage: adversarial.py --gur PATH [--family NAME ...] [--exact] [--list]
Exit status 0 when every case holds, 1 otherwise (each failure printed).
"""
import argparse
import json
import os
import re
import resource
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "benchmarks"))
from partition_scaling import comb_task  # noqa: E402  (the n-vertex comb of docs/cell-partition.md)
EXAMPLE = os.path.join(ROOT, "examples", "peg-in-hole.json")
CLI_DATA = os.path.join(ROOT, "tests", "cli", "data")

# A number printed as NaN or infinity: the words alone (not inside a word,
# not quoted back from the user's own text). The one exception is the exact
# orientation t = tan(phi/2) = inf (phi = pi), which --t takes and prints
# under that name.
NONFINITE = re.compile(r'(?<![A-Za-z_"\'])(?<!t = )(?<!tan\(phi/2\) = )[-+]?(nan|inf|infinity)'
                       r'(?![A-Za-z_"\'])', re.I)


class Case:
    def __init__(self, family, name, args, exit, stdin=None, timeout=60.0, stderr=None,
                 stdout=None, check=None, setup=None, stdout_file=None, preexec=None):
        self.family, self.name, self.args, self.exit = family, name, args, exit
        self.stdin, self.timeout = stdin, timeout
        self.stderr, self.stdout = stderr, stdout
        self.check, self.setup = check, setup
        self.stdout_file, self.preexec = stdout_file, preexec


def task(scale=1.0, **over):
    t = json.load(open(EXAMPLE))
    t["moving"]["vertices"] = [[x * scale, y * scale] for x, y in t["moving"]["vertices"]]
    for s in t["static"]:
        s["vertices"] = [[x * scale, y * scale] for x, y in s["vertices"]]
        s["eps"] *= scale
        s["eps_t"] *= scale
    t["moving"]["eps"] *= scale
    t["moving"]["eps_t"] *= scale
    t.update(over)
    return t


def query(body_key, body, t=None):
    return json.dumps({"task": t if t is not None else task(), body_key: body})


ESTIMATE = {"contact": {"type": "B", "vertex": 0, "object": 0, "edge": 5},
            "observations": [[-0.23, -5, 0], [-0.21, -10, 0.001]]}

# --- options -----------------------------------------------------------------

UINT_BAD = ["", "-1", "-0", "+1", "1.5", "1e3", "0x10", "010", "99999999999999999999999",
            "18446744073709551616", "nan", "inf", "abc", " 3", "3 ", "1,5"]
INT_BAD = ["", "+1", "1.5", "0x10", "010", "99999999999999999999999", "nan", "abc", " 3"]
FLOAT_BAD = ["", "nan", "NaN", "inf", "-inf", "infinity", "1e999", "-1e400", "0x1p3", ".5", "5.",
             "+1", "abc", "1,5", " 1", "1 ", "1e", "--"]


def option_cases(exact, tmp):
    q = query("estimate", ESTIMATE)
    opts = [  # (command args before the option, option, kind, stdin)
        (["eval"], "--indent", "int", q),
        (["demo"], "--seed", "uint", None),
        (["demo"], "--steps", "int", None),
        (["slice", "--float"], "--phi", "float", None),
        (["slice", "--phi", "0.05"], "--tolerance", "float", None),
    ]
    if exact:
        opts += [
            (["certify"], "--cases", "uint", None),
            (["certify", "--cases", "1"], "--slices", "uint", None),
            (["certify", "--cases", "1"], "--partitions", "uint", None),
            (["certify", "--cases", "1"], "--seed", "uint", None),
            (["certify"], "--case", "int", None),
            (["certify", "--cases", "1"], "--bits", "uint", None),
            (["certify", "--cases", "1"], "--max-bits", "uint", None),
            (["certify", "--cases", "1"], "--progress-interval", "float", None),
        ]
    # The program lists its commands in its help ("execute" only with gur::sim).
    listing = subprocess.run([GUR, "--help"], capture_output=True, text=True).stdout
    has_execute = re.search(r"^\s+execute\b", listing, re.M) is not None
    if has_execute:
        opts += [
            (["execute"], "--runs", "uint", None),
            (["execute", "--runs", "1"], "--seed", "uint", None),
            (["execute", "--runs", "1"], "--jobs", "uint", None),
            (["execute", "--runs", "1"], "--mu", "float", None),
        ]
    if exact:
        opts += [(["plan", "--to", "0,-15,0"], "--length", "float", None)]
    out = []
    for pre, opt, kind, stdin in opts:
        bad = {"uint": UINT_BAD, "int": INT_BAD, "float": FLOAT_BAD}[kind]
        for v in bad:
            out.append(Case("options", f"{' '.join(pre)} {opt}={v!r}", pre + [f"{opt}={v}"], 2,
                            stdin=stdin, stderr=re.escape(opt), timeout=20))
    # Out-of-range values that parse.
    ranges = [(["eval"], "--indent", ["-2", "17", "100000", "2147483648"], q),
              (["demo"], "--steps", ["0", "-1", "10001"], None)]
    if exact:
        ranges += [(["certify"], "--cases", ["1000000000001"], None),
                   (["certify", "--cases", "1"], "--bits", ["52", "65537"], None),
                   (["certify", "--cases", "1"], "--progress-interval", ["-1", "1e7"], None),
                   (["certify"], "--case", ["-1", "-5"], None)]
    for pre, opt, vals, stdin in ranges:
        for v in vals:
            out.append(Case("options", f"{' '.join(pre)} {opt}={v} (out of range)",
                            pre + [f"{opt}={v}"], 2, stdin=stdin, stderr=re.escape(opt),
                            timeout=20))
    obs = os.path.join(CLI_DATA, "observations.csv")
    for v in ["", "1", "1,2,3", "-1,0", "0,-1", "0,1.5708", "nan,0", "0x1,0", "1e999,0", "1e-300,0",
              "0,", ",0"]:
        out.append(Case("options", f"estimate --sensing={v!r}",
                        ["estimate", "--task", EXAMPLE, "--contact", "B:A.v0-B0.e5",
                         "--observations", obs, f"--sensing={v}"], 2, stderr="--sensing",
                        timeout=20))
        out.append(Case("options", f"demo --sensing={v!r}", ["demo", f"--sensing={v}"], 2,
                        stderr="--sensing", timeout=20))
    lists = ["", "1", "1,2", "1,2,3,4", "nan,0,0", "0x1,0,0", "1e999,0,0", "0,,0", ",0,0", "0,0,"]
    if exact:
        for opt in ["--from", "--to"]:
            for v in lists:
                out.append(Case("options", f"plan {opt}={v!r}", ["plan", f"{opt}={v}"], 2,
                                stderr=re.escape(opt), timeout=20))
    if has_execute:
        for opt in ["--sensing", "--reading"]:
            for v in ["", "1", "1,2,3", "-1,0", "0,-1", "0,1.5708", "nan,0", "0x1,0", "1e999,0",
                      "0,", ",0"]:
                out.append(Case("options", f"execute {opt}={v!r}", ["execute", "--runs", "1", f"{opt}={v}"],
                                2, stderr=re.escape(opt), timeout=20))
        for v in ["0", "100001"]:
            out.append(Case("options", f"execute --runs={v} (out of range)", ["execute", f"--runs={v}"], 2,
                            stderr="--runs", timeout=20))
        out.append(Case("options", "execute --estimation=sometimes",
                        ["execute", "--estimation=sometimes"], 2, stderr="--estimation", timeout=20))
    # The separate-argument form of a negative count.
    out.append(Case("options", "demo --steps -1 (two arguments)", ["demo", "--steps", "-1"], 2,
                    timeout=20))
    if exact:
        for combo in [["--merge", "r.json", "--cases", "3"], ["--merge", "r.json", "--seed", "2"],
                      ["--replay", "q.json", "--report", "r.json"],
                      ["--replay", "q.json", "--json"], ["--case", "3", "--json"],
                      ["--case", "3", "--report", "r.json"], ["--case", "3", "--cases", "9"]]:
            out.append(Case("options", f"certify {' '.join(combo)}: an option the mode ignores",
                            ["certify"] + combo, 2, stderr="excludes", timeout=20))
    for bad in ["", "x", "1/0", "0/1/2", "-1/2", "2/2", "1/-2", "0x1/2", "1/2x"]:
        if exact:
            out.append(Case("options", f"certify --shard={bad!r}",
                            ["certify", "--cases", "1", f"--shard={bad}"], 2,
                            stderr="--shard", timeout=20))
    for opt, v in [("--view", "0,0,1"), ("--view", "0,0,1,1,5"), ("--view", "nan,0,1,1"),
                   ("--view", "0x1,0,1,1"), ("--view", "1,1,0,0"), ("--at", "1"),
                   ("--at", "1,inf"), ("--at", "1,2,"), ("--svg", "")]:
        out.append(Case("options", f"slice {opt}={v!r}",
                        ["slice", "--float", "--phi", "0.05", "--svg", "/tmp/gur-adv-unused.svg",
                         f"{opt}={v}"], 2, stderr=re.escape(opt), timeout=20))
    for cmd in [["validate"], ["describe"], ["eval", "--input"], ["slice", "--phi", "0"],
                ["partition", "--float"]]:
        out.append(Case("options", f"{' '.join(cmd)} with an empty file name", cmd + [""], 2,
                        timeout=20))
    return out

# --- inputs ------------------------------------------------------------------


def input_cases(exact, tmp):
    good = query("estimate", ESTIMATE)
    out = [
        Case("inputs", "eval: bytes after the document", ["eval"], 2, stdin=good + " {}",
             stdout="syntax"),
        Case("inputs", "eval: a NUL then junk", ["eval"], 2, stdin=good + "\0 junk",
             stdout="NUL"),
        Case("inputs", "eval: a NUL inside", ["eval"], 2, stdin=good[:20] + "\0" + good[20:],
             stdout="NUL"),
        Case("inputs", "validate: a NUL after the task", ["validate", "-"], 2,
             stdin=open(EXAMPLE).read() + "\0garbage", stderr="NUL"),
        Case("inputs", "eval: an unknown key in an estimate query", ["eval"], 2,
             stdin=query("estimate", dict(ESTIMATE, extra=1)), stdout="unknown_key"),
        Case("inputs", "eval: a repeated key", ["eval"], 2,
             stdin=good[:-1] + ', "estimate": {}}', stdout="duplicate_key"),
        Case("inputs", "eval: a number beyond a double", ["eval"], 2,
             stdin=good.replace("-0.23", "1e999"), stdout="non_finite|finite"),
        Case("inputs", "validate: a coordinate beyond a double", ["validate", "-"], 2,
             stdin=open(EXAMPLE).read().replace("[-30, -20]", "[-1e999, -20]")),
        Case("inputs", "validate: deep nesting", ["validate", "-"], 2,
             stdin="[" * 100000 + "]" * 100000),
        Case("inputs", "eval: a task file instead of a query", ["eval"], 2,
             stdin=open(EXAMPLE).read(), stdout="not_a_query"),
        Case("inputs", "eval: an empty input", ["eval"], 2, stdin=""),
        Case("inputs", "eval: invalid UTF-8 in a key", ["eval"], 2,
             stdin='{"task": {}, "estimate": {}, "\xff": 1}'),
        Case("inputs", "describe: a name with a terminal escape sequence", ["describe", "-"], 2,
             stdin=json.dumps(task(name="evil\x1b[2J\x07")), stderr="control_character|control"),
        Case("inputs", "validate: units with a C1 control (CSI)", ["validate", "-"], 2,
             stdin=json.dumps(task(units="mm\x9b2J")), stderr="control"),
        Case("inputs", "estimate: --task - and --observations - together",
             ["estimate", "--task", "-", "--contact", "B:A.v0-B0.e5", "--observations", "-"], 2,
             stdin=open(EXAMPLE).read(), stderr="standard input"),
    ]
    if exact:
        out += [
            Case("inputs", "eval: an unknown key in a slice query", ["eval"], 2,
                 stdin=query("slice", {"phi": 0.05, "bogus": 1}), stdout="unknown_key"),
            Case("inputs", "eval: an unknown key in a partition query", ["eval"], 2,
                 stdin=query("partition", {"bogus": 1})),
            Case("inputs", "eval: a slice query's t of a million digits", ["eval"], 2,
                 stdin=query("slice", {"t": "1" * 1000000 + "/3"}), stdout="too_large",
                 timeout=10),
            Case("inputs", "slice --t of a million digits", ["slice", "--t", "1" * 100000], 2,
                 stderr="--t", timeout=10),
        ]
    # CSV and JSON read the same text as the same number, or refuse it alike.
    csv_path = os.path.join(tmp, "obs.csv")
    for text, ok in [("0x1p3", False), ("inf", False), ("nan", False), ("1e999", False),
                     ("+1", False), (".5", False), ("5.", False), ("1e-400", True),
                     ("-0", True), ("1E2", True), ("0.1e-1", True)]:
        def setup(text=text):
            with open(csv_path, "w") as f:
                f.write(f"x,y,phi\n-0.23,-5,{text}\n")
        out.append(Case("inputs", f"estimate: CSV number {text!r}",
                        ["estimate", "--task", EXAMPLE, "--contact", "B:A.v0-B0.e5",
                         "--observations", csv_path, "--json"], 0 if ok else 2, setup=setup,
                        stderr=None if ok else r"obs\.csv:2:\d+"))
        js = query("estimate", {"contact": "B:A.v0-B0.e5", "observations": [[-0.23, -5, 0]]})
        js = js.replace("[-0.23, -5, 0]", f"[-0.23, -5, {text}]")
        out.append(Case("inputs", f"eval: JSON number {text!r}", ["eval"], 0 if ok else 2,
                        stdin=js))
    out.append(Case("inputs", "CSV and JSON give the same answer for the same numbers",
                    ["estimate", "--task", EXAMPLE, "--contact", "B:A.v0-B0.e5",
                     "--observations", os.path.join(CLI_DATA, "observations.csv"), "--json"], 0,
                    check=lambda r: csv_matches_eval(r)))
    return out


def csv_matches_eval(result):
    rows = []
    for line in open(os.path.join(CLI_DATA, "observations.csv")):
        line = line.strip()
        if not line or line.startswith("#") or line.startswith("x"):
            continue
        rows.append(line)
    text = ('{"task": ' + open(EXAMPLE).read() + ', "estimate": {"contact": "B:A.v0-B0.e5", '
            '"observations": [' + ", ".join("[" + r + "]" for r in rows) + "]}}")
    p = subprocess.run([GUR, "eval"], input=text.encode(), capture_output=True, timeout=30)
    a = json.loads(result.stdout)
    b = json.loads(p.stdout)
    if a != b:
        return "gur estimate --json and gur eval differ on the same numbers"
    return None

# --- outputs -----------------------------------------------------------------


def no_xfsz():
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (1000, 1000))


def output_cases(exact, tmp):
    # Every command's ordinary output, text and JSON: no NaN or infinity.
    out = [Case("outputs", f"{' '.join(a)}: ordinary output", a, 0, timeout=120, stdin=i)
           for a, i in [(["describe"], None), (["describe", "--json"], None),
                        (["validate", "--json", EXAMPLE], None), (["demo"], None),
                        (["demo", "--json", "--steps", "3"], None),
                        (["slice", "--float", "--phi", "0.05"], None),
                        (["slice", "--float", "--phi", "0", "--json"], None),
                        (["partition", "--float"], None),
                        (["partition", "--float", "--json"], None),
                        (["eval"], query("estimate", ESTIMATE)),
                        (["estimate", "--task", EXAMPLE, "--contact", "B:A.v0-B0.e5",
                          "--observations", os.path.join(CLI_DATA, "observations.csv")], None)]]
    if exact:
        out += [Case("outputs", f"{' '.join(a)}: ordinary output", a, 0, timeout=120)
                for a in [["slice", "--phi", "0.05"], ["slice", "--t", "1/40", "--json"],
                          ["partition", "--json"]]]
        # (The text of the exact partition names the exact orientation
        # t = tan(pi/2) "inf" in its C-item table's t columns, as --t takes
        # it: the name of a point of the projective line, not a printed
        # floating-point infinity; docs/limits.md.)
    if os.path.exists("/dev/full"):
        for args in [["describe"], ["describe", "--json"], ["validate", EXAMPLE],
                     ["demo", "--steps", "2"], ["slice", "--float", "--phi", "0.05"]]:
            out.append(Case("outputs", f"{' '.join(args)} > /dev/full", args, 1,
                            stdout_file="/dev/full", stderr="error writing standard output"))
        out.append(Case("outputs", "eval > /dev/full", ["eval"], 1,
                        stdin=query("estimate", ESTIMATE), stdout_file="/dev/full",
                        stderr="error writing standard output"))
    for args in [["describe"], ["validate", EXAMPLE]]:
        out.append(Case("outputs", f"{' '.join(args)} with standard output closed", args, 1,
                        stdout_file="closed", stderr="standard output is closed"))
    svg = os.path.join(tmp, "slice.svg")
    keep = "<svg>the good drawing</svg>\n"

    def put_good():
        with open(svg, "w") as f:
            f.write(keep)

    def kept(_):
        left = open(svg).read()
        if left != keep:
            return f"--svg left {len(left)} bytes instead of the previous file"
        strays = [n for n in os.listdir(tmp) if n.startswith("slice.svg.tmp")]
        return f"temporary files left: {strays}" if strays else None
    out.append(Case("outputs", "slice --svg: a failed write leaves the previous file",
                    ["slice", "--float", "--phi", "0.05", "--svg", svg], 1, setup=put_good,
                    preexec=no_xfsz, check=kept, stderr="cannot write"))
    out.append(Case("outputs", "slice --svg into a missing directory is refused first",
                    ["slice", "--float", "--phi", "0.05", "--svg",
                     os.path.join(tmp, "no", "such", "dir", "x.svg")], 2, stderr="--svg",
                    stdout="^$"))
    out.append(Case("outputs", "slice --svg onto a directory is refused first",
                    ["slice", "--float", "--phi", "0.05", "--svg", tmp], 2, stderr="directory",
                    stdout="^$"))
    if exact:
        rep = os.path.join(tmp, "report.json")

        def put_report():
            with open(rep, "w") as f:
                f.write(keep)

        def report_kept(_):
            return None if open(rep).read() == keep else "--report was truncated in place"
        out += [
            Case("outputs", "certify --report into a missing directory is refused first",
                 ["certify", "--cases", "100000", "--report",
                  os.path.join(tmp, "missing", "r.json")], 2, stderr="--report", timeout=10),
            Case("outputs", "certify --out under a file is refused first",
                 ["certify", "--cases", "100000", "--out", os.path.join(EXAMPLE, "x")], 2,
                 stderr="--out", timeout=10),
            Case("outputs", "certify --report: a failed write leaves the previous file",
                 ["certify", "--cases", "3", "--slices", "0", "--partitions", "0", "--quiet",
                  "--report", rep], 1, setup=put_report, preexec=no_xfsz, check=report_kept,
                 stderr="cannot write", timeout=60),
        ]
    return out

# --- merge -------------------------------------------------------------------


def merge_cases(exact, tmp):
    if not exact:
        return []
    base = os.path.join(tmp, "shard-0.json")
    other = os.path.join(tmp, "shard-1.json")
    out = []
    made = {}

    def make():
        if made:
            return
        for k, path in [(0, base), (1, other)]:
            subprocess.run([GUR, "certify", "--cases", "6", "--slices", "0", "--partitions", "0",
                            "--shard", f"{k}/2", "--quiet", "--report", path,
                            "--out", os.path.join(tmp, "fail")],
                           capture_output=True, timeout=120, check=True)
        made["ok"] = True

    def crafted(name, mutate, expect=2, pattern=r"crafted-\d+\.json: \S"):
        path = os.path.join(tmp, f"crafted-{len(out)}.json")

        def setup():
            make()
            r = json.load(open(other))
            mutate(r)
            with open(path, "w") as f:
                f.write(r if isinstance(r, str) else json.dumps(r))
        out.append(Case("merge", name, ["certify", "--merge", base, path], expect, setup=setup,
                        stderr=pattern, timeout=60))

    def first_quantity(r):
        return next(iter(r["quantities"].values()))

    crafted("a count that wraps", lambda r: first_quantity(r).update(checks=2**64 - 1))
    crafted("certified above checks",
            lambda r: first_quantity(r).update(certified=first_quantity(r)["checks"] + 1))
    crafted("another seed", lambda r: r.update(seed=r["seed"] + 1))
    crafted("another case count", lambda r: r.update(cases=r["cases"] + 1))
    crafted("the same shard twice", lambda r: r.update(shards=[0]))
    crafted("cases_run not the shard's", lambda r: r.update(cases_run=r["cases_run"] + 1))
    crafted("a shard beyond the count", lambda r: r.update(shards=[5]))
    crafted("a negative count", lambda r: first_quantity(r).update(checks=-1))
    crafted("a NaN worst ratio", lambda r: first_quantity(r).update(worst_ratio="nan"))
    crafted("a count as text", lambda r: r.update(cases_run="3"))

    def garbage(r):
        r.clear()
    crafted("an empty object", garbage)
    path = os.path.join(tmp, "trail.json")

    def trail():
        make()
        with open(path, "w") as f:
            f.write(open(other).read() + "\0{}")
    out.append(Case("merge", "a report with bytes after a NUL", ["certify", "--merge", base, path],
                    2, setup=trail, stderr="NUL", timeout=60))

    out.append(Case("merge", "the two genuine shards merge", ["certify", "--merge", base, other],
                    0, setup=make, timeout=60))
    return out

# --- scale -------------------------------------------------------------------


def scale_cases(exact, tmp):
    out = [
        Case("scale", "demo --steps beyond the limit is refused at once",
             ["demo", "--steps", "100000000"], 2, timeout=5),
        Case("scale", "eval --indent 100000 is refused (no buffer overrun)",
             ["eval", "--indent", "100000"], 2, stdin=query("estimate", ESTIMATE), timeout=5),
        Case("scale", "eval --indent at the limit answers", ["eval", "--indent", "16"], 0,
             stdin=query("estimate", ESTIMATE), timeout=10),
    ]
    comb = os.path.join(CLI_DATA, "peg-comb-40.json")
    for scale in ["1e300", "1e-300", "1e200", "1e-200"]:
        t = json.dumps(task(float(scale)))
        out += [Case("scale", f"the peg scaled by {scale}: validate", ["validate", "-"], 0, stdin=t,
                     timeout=10),
                Case("scale", f"the peg scaled by {scale}: float partition",
                     ["partition", "--float", "-"], 0, stdin=t, timeout=60),
                Case("scale", f"the peg scaled by {scale}: describe", ["describe", "-"], 0,
                     stdin=t, timeout=10)]
    big = task()
    big["static"][0]["vertices"][0] = [-1.7e308, -20]
    out += [Case("scale", "a coordinate above 2^1020 is refused at its path", ["validate", "-"], 2,
                 stdin=json.dumps(big), stderr=r"static\[0\]\.vertices\[0\]", timeout=10),
            Case("scale", "partition --float --max-seconds 0.5 of a 100-vertex comb stops, exit 1",
                 ["partition", "--float", "--max-seconds", "0.5", "-"], 1,
                 stdin=json.dumps(comb_task(100)), stderr="stopped after", timeout=30)]
    if exact:
        out += [
            Case("scale", "the peg scaled by 1e300: exact slice", ["slice", "--phi", "0.05", "-"], 0,
                 stdin=json.dumps(task(1e300)), timeout=60),
            Case("scale", "partition --max-seconds 2 of a 40-vertex comb stops with exit 1",
                 ["partition", "--max-seconds", "2", comb], 1, stderr="stopped after", timeout=30),
            Case("scale", "eval --max-seconds 2: a partition query of a 40-vertex comb stops",
                 ["eval", "--max-seconds", "2", "--input", "-"], 1,
                 stdin=query("partition", {}, json.load(open(comb))), stdout="budget_exceeded",
                 timeout=30),
            Case("scale", "certify --cases -1 is refused at once", ["certify", "--cases=-1"], 2,
                 timeout=5),
            Case("scale", "certify --cases 2^64 is refused at once",
                 ["certify", "--cases", "18446744073709551616"], 2, timeout=5),
        ]
    return out

# --- angles ------------------------------------------------------------------


def exact_pi_scaled(bits):
    """pi * 2**bits, to within 1, by Machin's formula in integers."""
    one = 1 << (bits + 16)

    def arctan_inv(x):
        total, term, k, x2 = 0, one // x, 1, x * x
        while term:
            total += term // k if (k // 2) % 2 == 0 else -(term // k)
            term //= x2
            k += 2
        return total
    return (16 * arctan_inv(5) - 4 * arctan_inv(239)) >> 16


def reduce_exactly(phi):
    """The double phi modulo 2 pi into (-pi, pi], computed exactly (phi is a
    rational with a power-of-two denominator) and rounded once."""
    bits = 2600
    num, den = float(phi).as_integer_ratio()
    scaled = num * (1 << bits) // den  # exact: den divides 2**1074
    two_pi = 2 * exact_pi_scaled(bits)
    k = (2 * scaled + two_pi) // (2 * two_pi)  # round(phi / 2 pi)
    return (scaled - k * two_pi) / (1 << bits)  # Python's int division rounds once


def at_the_angle(phi):
    def check(result):
        a = json.loads(result.stdout)["slice"]
        want = reduce_exactly(float(phi))
        got = a["phi_exact_t"]
        if abs(got - want) > 1e-9 * max(1.0, abs(want)) and abs(abs(got) - abs(want)) > 1e-9:
            return f"the exact slice is at phi = {got!r}, but {phi} reduces to {want!r}"
        return None
    return check


def angle_cases(exact, tmp):
    if not exact:
        return []
    out = []
    for phi in ["1e10", "-1e10", "1e22", "1e300", "-1e300", "1.7976931348623157e308",
                "1.5707963267948966", "3.141592653589793", "-3.141592653589793",
                "4.71238898038469", "6.283185307179586", "1e-300", "0.05"]:
        out.append(Case("angles", f"slice --phi {phi} --json: the exact slice at the angle phi is",
                        ["slice", "--phi", phi, "--json"], 0, check=at_the_angle(phi),
                        timeout=60))
    out.append(Case("angles", "slice --t inf: the exact orientation pi", ["slice", "--t", "inf"],
                    0, stdout="certified|uncertain", timeout=60))
    for phi in ["1e10", "-1e10", "1e300", "1.5707963267948966", "3.141592653589793",
                "4.71238898038469", "6.283185307179586", "1e22"]:
        out.append(Case("angles", f"slice --phi {phi}: exact and float at the same angle",
                        ["slice", "--phi", phi], 0, stdout="certified|uncertain", timeout=60))
    return out


FAMILIES = {"options": option_cases, "inputs": input_cases, "outputs": output_cases,
            "merge": merge_cases, "scale": scale_cases, "angles": angle_cases}


class Result:
    pass


def run(case, tmp):
    if case.setup:
        case.setup()
    stdin = case.stdin.encode("utf-8", "surrogateescape") if isinstance(case.stdin, str) else None
    stdout_target = subprocess.PIPE
    pass_fds = ()
    closed = case.stdout_file == "closed"
    if case.stdout_file and not closed:
        stdout_target = open(case.stdout_file, "wb")

    def pre():
        if closed:
            os.close(1)
        if case.preexec:
            case.preexec()
    t0 = time.monotonic()
    try:
        p = subprocess.run([GUR] + case.args, input=stdin, stdout=stdout_target,
                           stderr=subprocess.PIPE, timeout=case.timeout, preexec_fn=pre,
                           pass_fds=pass_fds, stdin=None if stdin is not None else subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return f"did not end within {case.timeout:.0f} s"
    finally:
        if stdout_target is not subprocess.PIPE:
            stdout_target.close()
    r = Result()
    r.stdout = (p.stdout or b"").decode("utf-8", "replace")
    r.stderr = p.stderr.decode("utf-8", "replace")
    r.seconds = time.monotonic() - t0
    if p.returncode < 0:
        return f"killed by signal {-p.returncode}; stderr: {r.stderr[-300:]}"
    if p.returncode != case.exit:
        return (f"exit {p.returncode}, owed {case.exit}; stderr: {r.stderr[-400:]!r}; "
                f"stdout: {r.stdout[-200:]!r}")
    for stream, text in [("stdout", r.stdout), ("stderr", r.stderr)]:
        m = NONFINITE.search(text)
        if m:
            return f"{stream} prints a non-finite number: ...{text[max(0, m.start() - 60):m.end() + 20]!r}"
    if case.stderr and not re.search(case.stderr, r.stderr, re.S):
        return f"stderr does not match /{case.stderr}/: {r.stderr[-400:]!r}"
    if case.stdout and not re.search(case.stdout, r.stdout, re.S | re.M):
        return f"stdout does not match /{case.stdout}/: {r.stdout[-400:]!r}"
    if case.check:
        return case.check(r)
    return None


def main():
    global GUR
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--gur", required=True, help="the gur program to test")
    ap.add_argument("--family", action="append", choices=sorted(FAMILIES),
                    help="run only these families (repeatable; default: all)")
    ap.add_argument("--exact", action="store_true",
                    help="the program has the exact reference (certify, exact slices)")
    ap.add_argument("--list", action="store_true", help="list the cases and exit")
    a = ap.parse_args()
    GUR = os.path.abspath(a.gur)
    families = a.family or sorted(FAMILIES)
    failures = 0
    total = 0
    with tempfile.TemporaryDirectory(prefix="gur-adversarial-") as tmp:
        for fam in families:
            cases = FAMILIES[fam](a.exact, tmp)
            for c in cases:
                total += 1
                if a.list:
                    print(f"{fam}: {c.name}")
                    continue
                why = run(c, tmp)
                if why:
                    failures += 1
                    print(f"FAIL {fam}: {c.name}: {why}")
                else:
                    print(f"ok   {fam}: {c.name}")
    if not a.list:
        print(f"{total - failures} passed, {failures} failed")
    return 1 if failures else 0


GUR = None
if __name__ == "__main__":
    sys.exit(main())
