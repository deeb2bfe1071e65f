#!/usr/bin/env python3
"""Lengths of the library's function definitions (a brace counter).

Lists every function (free, member, or a class's inline member) defined at
namespace or class scope whose body spans more than --max lines, from the
line of its name to its closing brace. Lambdas and local classes count
towards the function that holds them. With --allow FILE, a function listed
there (one `path:name` a line, `#` comments) may stay over the limit but not
grow past the length written beside it; the exit status is 1 when a function
not allowed is over the limit, or an allowed one grew.

  python3 scripts/function_lengths.py --max 120          # list
  python3 scripts/function_lengths.py --max 150 --allow scripts/long_functions.txt
"""
import argparse
import os
import re
import sys

DIRS = ["float", "exact", "compare", "motion", "sim", "io", "cli"]
EXTS = (".cpp", ".hpp", ".h", ".cc", ".cpp.in")
CONTROL = {"if", "for", "while", "switch", "catch", "return", "sizeof", "alignof", "decltype"}


def strip(text):
    """The text with comments, string and character literals blanked (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c == 'R' and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            k = text.find("(", i)
            delim = ")" + text[i + 2:k] + '"'
            j = text.find(delim, k)
            j = n if j < 0 else j + len(delim)
            out.append('""' + "".join(ch if ch == "\n" else " " for ch in text[i + 2:j - 1]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    # Preprocessor lines (and their continuations) blanked too.
    lines = "".join(out).split("\n")
    cont = False
    for k, ln in enumerate(lines):
        if cont or ln.lstrip().startswith("#"):
            cont = ln.endswith("\\")
            lines[k] = ""
    return "\n".join(lines)


def functions(path):
    text = strip(open(path, encoding="utf-8").read())
    stack = []  # (kind, start line, name)
    head_start = 0
    found = []
    line = 1
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c in ";":
            if not stack or stack[-1][0] in ("ns", "class"):
                head_start = i + 1
        elif c == "{":
            head = text[head_start:i]
            scope = stack[-1][0] if stack else "ns"
            kind = "other"
            name = ""
            if scope in ("ns", "class"):
                h = " ".join(head.split())
                h = re.sub(r"^\s*(public|private|protected)\s*:", "", h).strip()
                if re.search(r"\b(namespace|extern\s+\"\")", h) and "(" not in h:
                    kind = "ns"
                elif re.match(r"^(template\s*<.*>\s*)?(class|struct|union|enum)\b", h) and not re.search(r"\)\s*(const|noexcept|override|final|->|\{|$)", h):
                    kind = "class"
                elif "(" in h and not re.search(r"=\s*$", h):
                    m = re.search(r"([~\w:<>]+|operator\s*[^\s(]+)\s*\(", h)
                    if m and m.group(1).split("::")[-1] not in CONTROL:
                        kind = "func"
                        name = m.group(1)
                        # the line of the name
                        off = head.find(name.split("::")[0]) if name else 0
                        start = line - head[max(off, 0):].count("\n")
                        stack.append((kind, start, name))
                        head_start = i + 1
                        continue
                else:
                    kind = "init" if scope == "class" or "=" in h else "other"
            stack.append((kind, line, name))
            head_start = i + 1
        elif c == "}":
            if stack:
                kind, start, name = stack.pop()
                if kind == "func":
                    found.append((name, start, line, line - start + 1))
            if not stack or stack[-1][0] in ("ns", "class"):
                head_start = i + 1
    return found


SELF_TEST = r"""
#if defined(X)
#endif
namespace a {
struct S {
  int f() const { return 1; }
  void g(int x) {
    auto l = [&](int y) { return "}"; };
    for (int i = 0; i < x; ++i) {
      if (i) {}
    }
  }
};
int S2::h(int x) noexcept
{
  // }
  return x;
}
}
"""


def self_test():
    """The counter on a small text: names, lines, lambdas and literals."""
    import tempfile
    with tempfile.NamedTemporaryFile("w", suffix=".cpp", delete=False) as t:
        t.write(SELF_TEST)
    got = [(name, n) for name, _, _, n in functions(t.name)]
    os.unlink(t.name)
    want = [("f", 1), ("g", 6), ("S2::h", 5)]
    if got != want:
        print(f"self test: got {got}, want {want}")
        return 1
    print("self test: ok")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    ap.add_argument("--max", type=int, default=120)
    ap.add_argument("--allow", help="path:name length, one a line")
    ap.add_argument("--self-test", action="store_true", help="check the counter itself")
    a = ap.parse_args()
    if a.self_test:
        return self_test()
    allow = {}
    if a.allow:
        for ln in open(a.allow, encoding="utf-8"):
            ln = ln.split("#", 1)[0].strip()
            if ln:
                key, n = ln.rsplit(None, 1)
                allow[key] = int(n)
    bad = 0
    rows = []
    for d in DIRS:
        for dirpath, _, files in os.walk(os.path.join(a.root, d)):
            for f in sorted(files):
                if not f.endswith(EXTS):
                    continue
                p = os.path.join(dirpath, f)
                rel = os.path.relpath(p, a.root)
                for name, s, e, n in functions(p):
                    if n > a.max:
                        rows.append((n, rel, name, s))
    for n, rel, name, s in sorted(rows, reverse=True):
        key = f"{rel}:{name}"
        note = ""
        if a.allow is not None:
            if key not in allow:
                note = "  <- over the limit"
                bad += 1
            elif n > allow[key]:
                note = f"  <- grew past {allow[key]}"
                bad += 1
            else:
                note = "  (allowed)"
        print(f"{n:5d}  {rel}:{s}  {name}{note}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
