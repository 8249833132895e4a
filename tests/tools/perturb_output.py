#!/usr/bin/env python3
"""Copies a fracas output (or a reference) folder with one deliberate defect, so
that a test can show the comparison fails for it (standard library only).

perturb_output.py SRC DST arrest X        rupture times NaN beyond |x| > X m on x > 0
perturb_output.py SRC DST scale-slip-rate F   fault receivers' slip rate times F
perturb_output.py SRC DST drop-receiver X     the receiver at x = X m removed
perturb_output.py SRC DST drop-file NAME      the file NAME left out of the copy
perturb_output.py SRC DST scale-column FILE:COLUMN F   every value of COLUMN in FILE times F
perturb_output.py SRC DST nan-row FILE:COLUMN     COLUMN of FILE's middle row NaN
perturb_output.py SRC DST truncate FILE         FILE cut in the middle of its last third
                                                (what a kill mid-write would leave)
"""
import csv
import os
import shutil
import sys


def rewrite(path, change):
    with open(path) as f:
        rows = list(csv.DictReader(f))
        header = list(rows[0].keys()) if rows else []
    rows = [r for r in (change(r) for r in rows) if r is not None]
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=header)
        writer.writeheader()
        writer.writerows(rows)
    return len(rows)


def main():
    src, dst, mode, value = sys.argv[1:5]
    shutil.rmtree(dst, ignore_errors=True)
    shutil.copytree(src, dst)
    fault = os.path.join(dst, "fault")
    if mode == "arrest":
        def arrest(r):
            if float(r["x"]) > float(value):
                r["t_peak_strength"] = r["t_slip_rate"] = "nan"
            return r
        rewrite(os.path.join(fault, "rupture_time.csv"), arrest)
    elif mode == "scale-slip-rate":
        def scale(r):
            r["slip_rate"] = repr(float(r["slip_rate"]) * float(value))
            return r
        rewrite(os.path.join(fault, "receivers.csv"), scale)
    elif mode == "drop-receiver":
        rewrite(os.path.join(fault, "receivers.csv"),
                lambda r: None if abs(float(r["x"]) - float(value)) < 1e-6 else r)
    elif mode == "scale-column":
        name, column = value.split(":")
        factor = float(sys.argv[5])

        def scale_column(r):
            r[column] = repr(float(r[column]) * factor)
            return r
        rewrite(os.path.join(dst, name), scale_column)
    elif mode == "nan-row":
        name, column = value.split(":")
        with open(os.path.join(dst, name)) as f:
            middle = (sum(1 for _ in f) - 1) // 2
        rows = iter(range(10**9))

        def nan_middle(r):
            if next(rows) == middle:
                r[column] = "nan"
            return r
        rewrite(os.path.join(dst, name), nan_middle)
    elif mode == "truncate":
        path = os.path.join(dst, value)
        size = os.path.getsize(path)
        with open(path, "r+b") as f:
            f.truncate(size - size // 6 - 3)
    elif mode == "drop-file":
        os.remove(os.path.join(dst, value))
    else:
        sys.exit(f"unknown mode {mode}")
    print(f"{dst}: {mode} {value}")


if __name__ == "__main__":
    main()
