#!/usr/bin/env python3
"""The figures a README quotes are those of the results files they cite.

Usage: claims_check.py ROOT FILE.md [FILE.md ...]

A quoted figure is marked in the Markdown source, right after the number, by

    388 s<!-- figure: case-study-scenes/wall_time_quickstart -->
    5920 fractures<!-- figure: case-study-scenes/wall_time_quickstart #4 -->

(invisible when rendered): the benchmark whose `results/figures.txt` holds
it, the figure's name there and, after `#`, which number of the figure's
value (0 the first, the default). The number checked is the last one before
the mark on its line; it must equal the results' value rounded to the
digits the README prints (a README may round, never differ). Fails on a mark
whose benchmark, figure or number is missing, on a figure that differs, and
when a file has no mark at all. Standard library only.
"""
import os
import re
import sys

MARK = re.compile(r"<!--\s*figure:\s*([\w.-]+)/(\S+?)(?:\s+#(\d+))?\s*-->")
NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


def figures(root, benchmark, cache={}):
    path = os.path.join(root, "benchmarks", benchmark, "results", "figures.txt")
    if path not in cache:
        cache[path] = None
        if os.path.exists(path):
            cache[path] = dict(re.findall(r"^figure: (\S+): (.*)$", open(path).read(), re.M))
    return cache[path], path


def agrees(claimed, actual):
    """claimed is actual rounded to claimed's printed digits."""
    mantissa = claimed.lower().split("e")[0]
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    exponent = int(claimed.lower().split("e")[1]) if "e" in claimed.lower() else 0
    unit = 10.0 ** (exponent - decimals)
    return abs(float(claimed) - actual) <= 0.5 * unit * (1 + 1e-9)


def check_file(root, name):
    failures, checked = [], 0
    for number, line in enumerate(open(name), 1):
        position = 0
        for mark in MARK.finditer(line):
            before = line[position:mark.start()]
            position = mark.end()
            where = f"{os.path.relpath(name, root)}:{number}"
            benchmark, figure, index = mark.group(1), mark.group(2), int(mark.group(3) or 0)
            numbers = NUMBER.findall(re.sub(r"<!--.*?-->", "", before))
            table, path = figures(root, benchmark)
            if not numbers:
                failures.append(f"{where}: no number before the mark of {benchmark}/{figure}")
            elif table is None:
                failures.append(f"{where}: {os.path.relpath(path, root)} does not exist")
            elif figure not in table:
                failures.append(f"{where}: {figure} is not in {os.path.relpath(path, root)}")
            else:
                values = NUMBER.findall(table[figure])
                if index >= len(values):
                    failures.append(f"{where}: {figure} has no number #{index} (<{table[figure]}>)")
                elif not agrees(numbers[-1], float(values[index])):
                    failures.append(f"{where}: says {numbers[-1]}, {benchmark}/{figure} #{index} is "
                                    f"{values[index]} (<{table[figure]}>)")
                else:
                    checked += 1
    return failures, checked


def main():
    root, files = sys.argv[1], sys.argv[2:]
    failed = False
    for name in files:
        failures, checked = check_file(root, name)
        for f in failures:
            print(f"FAIL: {f}")
        if checked == 0 and not failures:
            print(f"FAIL: {os.path.relpath(name, root)} marks no figure")
            failed = True
        print(f"{os.path.relpath(name, root)}: {checked} figures agree with their results, {len(failures)} differ")
        failed = failed or bool(failures)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
