#!/usr/bin/env python3
"""contrib/damage_zone_width.py on a network with a known envelope.

Writes a fractures.csv whose extensional-side envelope is y = 0.1 x (in R_0)
in every 0.5 R_0 column of the tip x > 0 and y = 0.1 x + 0.2 of the tip
x < 0, over 2.5 <= |x| < 20 R_0, plus fractures that must not count: on the
compressional side (farther out), and with D below the threshold (farther
still). Exact answers: the mean over x = 5 +- 2.5 R_0 and both tips (20
column maxima), the single-column widths at the station, the along-fault
width over 5-20 R_0 (60 columns, mean 1.35 R_0), its standard error from
the tips' difference (0.2 in each of 6 blocks of 2.5 R_0: 0.2 / (2 sqrt 6))
and the columns within 0.1 R_0 of a 2 R_0 band's edge (2 + 6).
Usage: damage_zone_width_check.py SCRIPT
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
        for i in range(35):
            x = 2.5 + 0.5 * i + 0.25  # column centre
            top = 0.1 * x + (0.2 if tip < 0 else 0.0)
            if x < 7.5:
                maxima.append(top)
            # extensional side: x y < 0; two fractures per column, the envelope the farther
            rows += [row(tip * x, -tip * top, 1.0), row(tip * x, -tip * 0.5 * top, 0.5)]
            rows.append(row(tip * x, tip * 3.0, 1.0))  # compressional side
            rows.append(row(tip * x, -tip * 3.5, 0.005))  # not activated (D < 0.01)
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "fractures.csv"), "w") as f:
            f.write("x0,y0,x1,y1,length,D,D_T,t_activation,slip,opening,G_I,G_II\n" + "\n".join(rows) + "\n")
        out = subprocess.run([sys.executable, script, d, "--r0", str(R0), "--stations", "5", "--along", "5:20",
                              "--band", "2", "--band-margin", "0.1"],
                             capture_output=True, text=True, check=True).stdout
    print(out)
    failures = 0
    mean = sum(maxima) / len(maxima)
    found = re.search(r"^figure: envelope_mean_at_5_R0: (\S+) R_0", out, re.M)
    line = re.search(r"^\s+5\s+\S+\s+\S+\s+\S+\s+\((\d+)\)\s+(\S+) / (\S+)", out, re.M)
    along = re.search(r"^figure: damage_zone_width_5_20_R0: (\S+) R_0 \(s.e. (\S+), (\d+) columns\)", out, re.M)
    edge = re.search(r"^figure: columns_at_band_edge: (\d+) of (\d+)", out, re.M)
    checks = [
        (found is not None and abs(float(found.group(1)) - mean) < 1e-3,
         f"envelope mean {found.group(1) if found else None} = {mean:.3f} R_0"),
        (line is not None and int(line.group(1)) == 20, "20 columns sampled"),
        # the station column [4.5, 5.5) R_0 holds the columns centred at 4.75 and 5.25
        (line is not None and abs(float(line.group(2)) - 0.525) < 1e-3 and abs(float(line.group(3)) - 0.725) < 1e-3,
         "single-column widths 0.525 / 0.725 R_0 at the station"),
        (along is not None and abs(float(along.group(1)) - 1.35) < 1e-4 and int(along.group(3)) == 60,
         f"along-fault width {along.group(1) if along else None} = 1.35 R_0 over 60 columns"),
        (along is not None and abs(float(along.group(2)) - 0.1 / 6 ** 0.5) < 1e-4,
         f"its standard error {along.group(2) if along else None} = 0.2 / (2 sqrt 6) = {0.1 / 6 ** 0.5:.4f} R_0"),
        (edge is not None and edge.groups() == ("8", "60"), "8 of 60 columns at the band edge"),
    ]
    for ok, text in checks:
        print(("ok:   " if ok else "FAIL: ") + text)
        failures += not ok
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
