#!/usr/bin/env python3
"""The supershear transition of a run, on both sides, from the run's own
fault points: contrib/rupture_velocity.py (the first x from which the
rupture speed, the least-squares slope of t_r over +-R_0/2, stays above c_s
for 2 R_0) on OUTPUT/fault/rupture_time.csv.

Usage: transition_check.py CONTRIB_RUPTURE_VELOCITY OUTPUT --r0 R0 --cs CS
                           [--before X] [--after X]   (in R_0)
Fails when a side has no transition (NaN), or one outside the bounds given.
"""
import argparse
import math
import re
import subprocess
import sys


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("script")
    parser.add_argument("output")
    parser.add_argument("--r0", type=float, required=True)
    parser.add_argument("--cs", type=float, required=True)
    parser.add_argument("--before", type=float, default=math.inf)
    parser.add_argument("--after", type=float, default=-math.inf)
    args = parser.parse_args()
    result = subprocess.run([sys.executable, args.script, args.output, "--r0", str(args.r0), "--cs", str(args.cs)],
                            capture_output=True, text=True)
    print(result.stdout, end="")
    failures = 0
    for side in ("right", "left"):
        m = re.search(rf"^figure: supershear_transition_{side}: (\S+) R_0", result.stdout, re.M)
        x = float(m.group(1)) if m else math.nan
        ok = math.isfinite(x) and args.after <= x <= args.before
        print(("ok:   " if ok else "FAIL: ") +
              f"{side}: supershear transition at {x:.3f} R_0 (within [{args.after:g}, {args.before:g}] R_0)")
        failures += not ok
    if result.returncode != 0 or failures:
        print(f"{failures} check(s) failed" + (f", the script exited {result.returncode}" if result.returncode else ""))
        sys.exit(1)
    print("all checks passed")


if __name__ == "__main__":
    main()
