#!/usr/bin/python3
"""Functions longer than N lines in the project's C++ (a brace-matching heuristic).

    tools/long_functions.py [--max 80] [paths...]

A function counts from the line of its opening brace to its closing one. A
function that is long for a reason says so in a comment `// long: <why>` on
one of the three lines above its signature; such functions are listed apart.
Exit 1 when an unexplained one is over the limit.
"""
import argparse
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_DIRS = ["src", "components", "scheduler"]
CONTROL = re.compile(r"^\s*(if|for|while|switch|else|do|try|catch|namespace|struct|class|enum|union|return|case)\b")
OPENS = re.compile(r"\)\s*(const)?\s*(noexcept)?\s*(override|final)?\s*(->[^{;]*)?\s*(:[^{;]*)?\{\s*$")


def strip(line):
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])*'", "''", line)
    return line.split("//", 1)[0]


def signature_start(lines, i):
    """The first line of the declaration whose body opens at line i (parentheses balanced)."""
    depth = 0
    for k in range(i, max(-1, i - 12), -1):
        s = strip(lines[k])
        depth += s.count(")") - s.count("(")
        if depth <= 0 and "(" in s:
            return k
    return None


def functions(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        s = strip(lines[i])
        start = signature_start(lines, i) if OPENS.search(s) else None
        head = strip(lines[start]) if start is not None else ""
        before_paren = head.split("(")[0]
        is_function = (start is not None and not CONTROL.match(head) and "=" not in before_paren
                       and "[" not in before_paren and re.search(r"[A-Za-z_]\w*\s*$", before_paren)
                       and not before_paren.strip().startswith(("{", "}")))
        if not is_function:
            i += 1
            continue
        depth, j = 0, i
        while j < len(lines):
            t = strip(lines[j])
            depth += t.count("{") - t.count("}")
            if depth <= 0:
                break
            j += 1
        name = re.search(r"([A-Za-z_~][\w:~]*)\s*$", before_paren).group(1)
        above = "\n".join(lines[max(0, start - 3):start])
        yield name, start + 1, j - start + 1, "// long:" in above
        i = j + 1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--max", type=int, default=80)
    ap.add_argument("paths", nargs="*")
    a = ap.parse_args()
    dirs = a.paths or [os.path.join(ROOT, d) for d in DEFAULT_DIRS]
    over, explained = [], []
    for d in dirs:
        for base, _, names in os.walk(d):
            for n in sorted(names):
                if not n.endswith((".cpp", ".h")):
                    continue
                p = os.path.join(base, n)
                for name, line, length, ok in functions(p):
                    if length > a.max:
                        (explained if ok else over).append((length, os.path.relpath(p, ROOT), line, name))
    for length, p, line, name in sorted(over, reverse=True):
        print(f"{p}:{line}: {name}: {length} lines")
    for length, p, line, name in sorted(explained, reverse=True):
        print(f"{p}:{line}: {name}: {length} lines (explained)")
    print(f"long_functions: {len(over)} over {a.max} lines without a reason, {len(explained)} with one")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
