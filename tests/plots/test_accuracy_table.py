#!/usr/bin/env python3
"""tools/plots/accuracy_table.py on a small generated trials.csv: the median
and its interval, r, the paired sign test, the --md and --png outputs, and a
bad file refused with exit 2 naming it. Run by ctest (plots_accuracy_table)."""
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOL = os.path.join(ROOT, "tools", "plots", "accuracy_table.py")
HEADER = "policy,budget,executed,dropped,final_valid,success,final_p_col,final_p_px,true_error_deg,trial\n"


def run(*args):
    return subprocess.run([sys.executable, TOOL, *args], capture_output=True, text=True)


def main():
    failures = []

    def check(cond, what):
        if not cond:
            failures.append(what)

    with tempfile.TemporaryDirectory() as d:
        csv_path = os.path.join(d, "trials.csv")
        rows = []
        # Nine trials at k = 1: the specialised policy is closer on every one.
        for t in range(9):
            rows.append(f"specialised,1,1,0,1,1,0,0.1,{0.1 * (t + 1):.3f},{t}")
            rows.append(f"pd,1,1,0,1,{int(t < 6)},0,0.1,{-0.2 * (t + 1):.3f},{t}")
        with open(csv_path, "w") as f:
            f.write(HEADER + "\n".join(rows) + "\n")
        md = os.path.join(d, "t.md")
        png = os.path.join(d, "t.png")
        r = run(csv_path, "--md", md, "--png", png)
        check(r.returncode == 0, f"exit {r.returncode}: {r.stderr}")
        out = r.stdout
        # Median of 0.1..0.9 is 0.5; of |-0.2..-1.8| is 1.0 (signs dropped).
        check("| specialised | 0.500 [" in out, "specialised median 0.500 missing:\n" + out)
        check("| pd | 1.000 [" in out, "pd median 1.000 missing:\n" + out)
        check("0.667 [" in out, "pd r = 6/9 missing:\n" + out)
        check("-0.500, 9/0" in out and "(better)" in out, "paired 9/0 better missing:\n" + out)
        check(os.path.exists(md) and open(md).read() == out, "--md does not hold the printed table")
        check(os.path.exists(png) and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", "--png wrote no PNG")
        check(not any(n.endswith(".tmp") or ".tmp." in n for n in os.listdir(d)), "a temporary file was left")
        bad = os.path.join(d, "bad.csv")
        with open(bad, "w") as f:
            f.write("a,b\n1,2\n")
        r = run(bad)
        check(r.returncode == 2 and bad in r.stderr and "not a trials.csv" in r.stderr,
              f"bad file: exit {r.returncode}, stderr {r.stderr!r}")
        r = run(os.path.join(d, "missing.csv"))
        check(r.returncode == 2 and "missing.csv" in r.stderr, f"missing file: exit {r.returncode}, {r.stderr!r}")
        r = run(csv_path, "--png")
        check(r.returncode != 0 and "--png needs a file name" in r.stderr, f"--png without a name: {r.stderr!r}")
    for f in failures:
        print("FAIL:", f)
    print(f"{'FAILED' if failures else 'ok'}: accuracy_table.py checks")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
