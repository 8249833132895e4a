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

--along A:B adds the along-fault width: the mean of the column maxima over
A <= |x| < B R_0, both tips, with its standard error from the two tips: they
sample the same distances independently, so per block of --block R_0 along
the fault the difference of their means estimates the scatter (the error
removes the growth of the width with |x|, which is physics, not sampling).
Given --band, it also counts the columns whose farthest fracture lies within
--band-margin of the breakable band's edge (there the band, not the physics,
sets the width).

Reads OUTPUT_DIR/fractures.csv (postprocessor `fractures`); fractures with
D >= --min-damage count, at their midpoints.

Usage: damage_zone_width.py OUTPUT_DIR --r0 R0 [--stations 5,10,15] [--window 2.5] [--column 0.5]
                            [--along 5:20 --block 2.5 --band 4 --band-margin 0.1]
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


def along_fault(points, start, stop, column, side):
    """The column maxima over start <= |x| < stop [R_0], tip x > 0 first, each tip in order of |x|."""
    count = int(round((stop - start) / column))
    return [[envelope(points, tip, start + i * column, column, side) for i in range(count)] for tip in (1, -1)]


def tip_difference_error(tips, block):
    """Standard error of the mean of both tips' column maxima: with a_k, b_k
    the tips' means over block k (of K), var = sum_k (a_k - b_k)^2 / (2K)^2."""
    a, b = ([statistics.mean(t[i:i + block]) for i in range(0, len(t), block)] for t in tips)
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b))) / (2 * len(a))


def along_fault_width(points, start, stop, column=0.5, side=-1, block_length=2.5, band=None, margin=0.0):
    """Mean, standard error, number of columns, columns at the band edge [R_0]."""
    tips = along_fault(points, start, stop, column, side)
    values = tips[0] + tips[1]
    error = tip_difference_error(tips, max(1, int(round(block_length / column))))
    at_edge = sum(v >= band - margin for v in values) if band is not None else 0
    return statistics.mean(values), error, len(values), at_edge, [statistics.mean(t) for t in tips]


def print_along_fault(points, args):
    start, stop = (float(v) for v in args.along.split(":"))
    mean, error, count, at_edge, per_tip = along_fault_width(points, start, stop, args.column, args.side,
                                                             args.block, args.band, args.band_margin)
    print(f"along-fault width over {start:g} <= |x| < {stop:g} R_0: {mean:.3f} R_0 ({count} columns, "
          f"tips {per_tip[0]:.3f} / {per_tip[1]:.3f}, s.e. {error:.3f})")
    print(f"figure: damage_zone_width_{start:g}_{stop:g}_R0: {mean:.4f} R_0 (s.e. {error:.4f}, {count} columns)")
    if args.band is not None:
        print(f"figure: columns_at_band_edge: {at_edge} of {count}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("output")
    parser.add_argument("--r0", type=float, required=True, help="R_0 [m]")
    parser.add_argument("--stations", default="5,10,15", help="x of the stations [R_0]")
    parser.add_argument("--window", type=float, default=2.5, help="half-length of the window [R_0]")
    parser.add_argument("--column", type=float, default=0.5, help="width of one envelope column [R_0]")
    parser.add_argument("--side", type=float, default=-1, help="extensional side: sign of x y (-1: x y < 0)")
    parser.add_argument("--min-damage", type=float, default=0.01)
    parser.add_argument("--along", help="A:B, the along-fault width over A <= |x| < B [R_0]")
    parser.add_argument("--block", type=float, default=2.5, help="block length along the fault for the error [R_0]")
    parser.add_argument("--band", type=float, help="half-width of the breakable band [R_0]")
    parser.add_argument("--band-margin", type=float, default=0.1, help="[R_0]")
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
    if args.along:
        print_along_fault(points, args)


if __name__ == "__main__":
    main()
