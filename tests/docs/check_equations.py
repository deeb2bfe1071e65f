"""docs/equations.md names only what exists (standard library only).

Every row of the table in docs/equations.md names, in backquotes, C++
entities (`gur::fast::cface`, `gur::compare::Quantity::cface_d`,
`gur::fast::BetaRange::beta_e`) and test files (`tests/float/test_cface.cpp`).
This check fails when one of them is gone, so the table cannot drift from
the tree:

  * `gur::NS::A[::B...]`: some header of NS's public include directory
    declares A (`struct A`, `class A`, `enum class A`, `using A =`, or a
    function `A(`), and that same header names every further component as a
    word (a member, a member function or an enumerator);
  * a path (it contains a '/'): the file exists in the tree.

It also checks that each paper equation (1)–(34) has its own row and that
every row fills its five columns (a missing twin is written out, with the
reason, never left blank).

usage: check_equations.py SOURCE_DIR
"""
import pathlib
import re
import sys

INCLUDE = {
    "fast": "float/include/gur/fast",
    "exact": "exact/include/gur/exact",
    "compare": "compare/include/gur/compare",
    "motion": "motion/include/gur/motion",
    "sim": "sim/include/gur/sim",
    "io": "io/include/gur/io",
}


def declares(text, name):
    pattern = (r"\b(?:struct|class|enum\s+class|enum|using)\s+" + re.escape(name) + r"\b"
               r"|\b" + re.escape(name) + r"\s*\(")
    return re.search(pattern, text) is not None


def check_entity(root, token, headers_cache):
    parts = token.removesuffix("()").split("::")
    if len(parts) < 3 or parts[0] != "gur" or parts[1] not in INCLUDE:
        return f"unknown namespace in `{token}`"
    ns, first, rest = parts[1], parts[2], parts[3:]
    if ns not in headers_cache:
        base = root / INCLUDE[ns]
        headers_cache[ns] = [(p, p.read_text(encoding="utf-8")) for p in sorted(base.rglob("*.hpp"))]
    for _, text in headers_cache[ns]:
        if declares(text, first) and all(re.search(r"\b" + re.escape(p) + r"\b", text) for p in rest):
            return None
    return f"`{token}`: no header of {INCLUDE[ns]}/ declares it"


def main():
    root = pathlib.Path(sys.argv[1])
    doc = root / "docs" / "equations.md"
    errors = []
    rows = []
    for n, line in enumerate(doc.read_text(encoding="utf-8").splitlines(), 1):
        if not line.startswith("|") or re.match(r"^\|\s*-", line):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells[0] in ("Definition",):
            continue
        if len(cells) != 5:
            errors.append(f"equations.md:{n}: {len(cells)} columns, 5 expected")
            continue
        if any(not c for c in cells):
            errors.append(f"equations.md:{n}: an empty cell (write the missing twin out, with the reason)")
        rows.append((n, cells))
    cache = {}
    names = 0
    for n, cells in rows:
        for token in re.findall(r"`([^`]+)`", " | ".join(cells[1:])):
            if token.startswith("gur::"):
                names += 1
                why = check_entity(root, token, cache)
                if why:
                    errors.append(f"equations.md:{n}: {why}")
            elif "/" in token:
                names += 1
                if not (root / token).exists():
                    errors.append(f"equations.md:{n}: `{token}` does not exist")
    firsts = [cells[0] for _, cells in rows]
    for k in range(1, 35):
        if not any(re.match(r"^\(" + str(k) + r"\)", f) for f in firsts):
            errors.append(f"equations.md: no row for equation ({k})")
    for section in ("§1", "§2", "§3", "§4", "§5", "§6", "§7"):
        if not any(f.startswith(section) for f in firsts):
            errors.append(f"equations.md: no row for SPEC {section}")
    for e in errors:
        print(e)
    print(f"{len(rows)} rows, {names} names checked, {len(errors)} errors")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
