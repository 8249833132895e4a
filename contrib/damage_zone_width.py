#!/usr/bin/env python3
"""The damage-zone width as a sampled envelope, with its scatter.

The width at one x (the farthest fracture within a column, what the
`fracture statistics` postprocessor prints) is one sample of a strongly
fluctuating envelope: on the low-resolution 2 km case the two rupture tips
of one run (statistically the same) give widths a factor 2-4 apart. This
script samples the envelope on the extensional side (x y < 0 for a
right-lateral fault: --side) in columns of --column R_0, for both tips
(x > 0 and x < 0), over a window x +- --window R_0 around each station, and
prints per station the mean of those maxima, their standard deviation, the
standard error of the mean, and the single-column width at the station (the
statistics' definition) per tip.

Reads OUTPUT_DIR/fractures.csv (postprocessor `fractures`); fractures with
D >= --min-damage count, at their midpoints.

Usage: damage_zone_width.py OUTPUT_DIR --r0 R0 [--stations 5,10,15] [--window 2.5] [--column 0.5]
"""
import argparse
import csv
import math
import os
import statistics


def midpoints(directory, min_damage, r0):
    with open(os.path.join(directory, "fractures.csv")) as f:
        rows = [r for r in csv.DictReader(f) if float(r["D"]) >= min_damage]
    return [((float(r["x0"]) + float(r["x1"])) / (2 * r0), (float(r["y0"]) + float(r["y1"])) / (2 * r0))
            for r in rows]


def envelope(points, tip, start, width, side):
    """The largest |y| on the extensional side in tip * x in [start, start + width)."""
    return max((abs(y) for x, y in points if start <= tip * x < start + width and side * x * y > 0), default=0.0)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("output")
    parser.add_argument("--r0", type=float, required=True, help="R_0 [m]")
    parser.add_argument("--stations", default="5,10,15", help="x of the stations [R_0]")
    parser.add_argument("--window", type=float, default=2.5, help="half-length of the window [R_0]")
    parser.add_argument("--column", type=float, default=0.5, help="width of one envelope column [R_0]")
    parser.add_argument("--side", type=float, default=-1, help="extensional side: sign of x y (-1: x y < 0)")
    parser.add_argument("--min-damage", type=float, default=0.01)
    args = parser.parse_args()
    points = midpoints(args.output, args.min_damage, args.r0)
    print(f"{len(points)} fractures (D >= {args.min_damage:g})")
    print("station [R_0]  mean  std  s.e.m.  (columns)  single column x>0 / x<0   [R_0]")
    for station in (float(s) for s in args.stations.split(",")):
        columns = int(round(2 * args.window / args.column))
        samples = [envelope(points, tip, station - args.window + i * args.column, args.column, args.side)
                   for tip in (1, -1) for i in range(columns)]
        mean, std = statistics.mean(samples), statistics.pstdev(samples)
        sem = std / math.sqrt(len(samples))
        single = [envelope(points, tip, station - args.column, 2 * args.column, args.side) for tip in (1, -1)]
        print(f"{station:12g}  {mean:.3f}  {std:.3f}  {sem:.3f}  ({len(samples)})  {single[0]:.3f} / {single[1]:.3f}")
        print(f"figure: envelope_mean_at_{station:g}_R0: {mean:.3f} R_0 (s.e.m. {sem:.3f})")


if __name__ == "__main__":
    main()
