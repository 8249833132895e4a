#!/usr/bin/env python3
"""contrib/damage_zone_width.py on a network with a known envelope.

Writes a fractures.csv whose extensional-side envelope is y = 0.1 * x (in R_0)
in every 0.5 R_0 column of both tips, plus fractures that must not count: on
the compressional side (farther out), and with D below the threshold (farther
still). The script's mean over x = 5 +- 2.5 R_0 and both tips must be the
mean of the 20 column maxima, exactly; its single-column widths those at the
station. Usage: damage_zone_width_check.py SCRIPT
"""
import os
import re
import subprocess
import sys
import tempfile

R0 = 1000.0


def row(x, y, damage):
    # a short fracture centred on (x, y) [R_0]
    return f"{(x - 0.01) * R0},{y * R0},{(x + 0.01) * R0},{y * R0},{0.02 * R0},{damage},0,1,0,0,nan,nan"


def main():
    script = sys.argv[1]
    rows, maxima = [], []
    for tip in (1, -1):
        for i in range(10):
            x = 2.5 + 0.5 * i + 0.25  # column centre
            top = 0.1 * x
            maxima.append(top)
            # extensional side: x y < 0; two fractures per column, the envelope the farther
            rows += [row(tip * x, -tip * top, 1.0), row(tip * x, -tip * 0.5 * top, 0.5)]
            rows.append(row(tip * x, tip * 3.0, 1.0))  # compressional side
            rows.append(row(tip * x, -tip * 3.5, 0.005))  # not activated (D < 0.01)
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "fractures.csv"), "w") as f:
            f.write("x0,y0,x1,y1,length,D,D_T,t_activation,slip,opening,G_I,G_II\n" + "\n".join(rows) + "\n")
        out = subprocess.run([sys.executable, script, d, "--r0", str(R0), "--stations", "5"],
                             capture_output=True, text=True, check=True).stdout
    print(out)
    failures = 0
    mean = sum(maxima) / len(maxima)
    found = re.search(r"^figure: envelope_mean_at_5_R0: (\S+) R_0", out, re.M)
    line = re.search(r"^\s+5\s+\S+\s+\S+\s+\S+\s+\((\d+)\)\s+(\S+) / (\S+)", out, re.M)
    checks = [
        (found is not None and abs(float(found.group(1)) - mean) < 1e-3,
         f"envelope mean {found.group(1) if found else None} = {mean:.3f} R_0"),
        (line is not None and int(line.group(1)) == 20, "20 columns sampled"),
        # the station column [4.5, 5.5) R_0 holds the columns centred at 4.75 and 5.25
        (line is not None and abs(float(line.group(2)) - 0.525) < 1e-3 and abs(float(line.group(3)) - 0.525) < 1e-3,
         "single-column widths 0.525 / 0.525 R_0 at the station"),
    ]
    for ok, text in checks:
        print(("ok:   " if ok else "FAIL: ") + text)
        failures += not ok
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
