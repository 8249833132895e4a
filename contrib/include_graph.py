#!/usr/bin/env python3
"""The include graph of fracas's headers, by floor, and the arrows that point up.

Usage: include_graph.py [ROOT] [--dot FILE] [--check]

Reads every `#include <fracas/...>` of include/fracas/**/*.h. Each header
sits on a floor (FLOORS below: the lowest holds the plain data and the laws,
the highest the time loop); a header may include headers of its own floor
or below. Prints the floors with their headers, then every arrow that
points to a higher floor ("up"). --dot writes the graph for Graphviz
(`dot -Tpng FILE`), one cluster per floor. --check exits 1 if an arrow
points up. Standard library only.
"""
import argparse
import os
import re
import sys

# Floor of each header (path under include/fracas/), lowest first. A
# contract (a plugin's interface, the postprocessors' view) must sit below
# the implementations it abstracts, so that it includes only data.
FLOORS = [
    ("base: files, parameters, plugins, checkpoints (no physics)", [
        "base/*"]),
    ("laws: the point laws as plain C++ (no deal.II)", [
        "laws/*"]),
    ("mesh: the triangulation and its tags", [
        "mesh/*"]),
    ("data: precomputed arrays, the medium, contracts of the parts", [
        "core/material.h", "core/offline_data.h", "core/edge_quadrature.h",
        "core/constant_strain.h", "core/simd.h", "core/pristine_pair.h", "core/compliance_correction.h", "core/leapfrog_work.h", "core/couplings.h",
        "core/node_ties.h", "core/tie_surface.h",
        "energy/*", "core/initial_stress_field.h", "core/point_source.h", "core/ghost_exchange.h",
        "core/boundary_conditions.h", "interfaces/fields.h"]),
    ("plugin contracts and their building blocks", [
        "interfaces/interface_law.h", "interfaces/springs.h",
        "interfaces/glue_dashpot.h", "interfaces/kernel_law.h",
        "interfaces/point_law.h", "interfaces/nucleation.h", "interfaces/tie_release.h",
        "initial_stress/*",
        "postprocess/postprocessor.h", "postprocess/view.h",
        "postprocess/fractures.h"]),
    ("the parts: operators, integrator, interface system", [
        "core/elastic_operator.h", "core/offline_data_builder.h",
        "core/time_integrator.h", "core/part_parameters.h",
        "interfaces/interface_system.h"]),
    ("postprocessing", [
        "postprocess/*"]),
    ("the time loop", [
        "time_loop.h"]),
]


def floor_of(header):
    for level, (_, patterns) in enumerate(FLOORS):
        for pattern in patterns:
            if pattern == header:
                return level
    for level, (_, patterns) in enumerate(FLOORS):
        for pattern in patterns:
            if pattern.endswith("/*") and header.startswith(pattern[:-1]):
                return level
    return None


def read_graph(root):
    base = os.path.join(root, "include", "fracas")
    graph = {}
    for directory, _, files in os.walk(base):
        for name in files:
            if name.endswith(".h"):
                path = os.path.join(directory, name)
                header = os.path.relpath(path, base)
                graph[header] = re.findall(r"^#include <fracas/([^>]+)>", open(path).read(), re.M)
    return graph


def write_dot(graph, path):
    with open(path, "w") as out:
        out.write("digraph fracas {\n  rankdir=BT;\n  node [shape=box, fontsize=10];\n")
        for level, (title, _) in enumerate(FLOORS):
            out.write(f'  subgraph cluster_{level} {{\n    label="{level}: {title}";\n')
            for header in sorted(h for h in graph if floor_of(h) == level):
                out.write(f'    "{header}";\n')
            out.write("  }\n")
        for header, includes in sorted(graph.items()):
            for target in includes:
                up = (floor_of(target) or 0) > (floor_of(header) or 0)
                out.write(f'  "{header}" -> "{target}"{" [color=red]" if up else ""};\n')
        out.write("}\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("root", nargs="?", default=".")
    parser.add_argument("--dot")
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    graph = read_graph(args.root)
    unplaced = sorted(h for h in graph if floor_of(h) is None)
    for level, (title, _) in enumerate(FLOORS):
        headers = sorted(h for h in graph if floor_of(h) == level)
        print(f"{level}. {title}: {len(headers)} headers")
        for header in headers:
            print(f"     {header}")
    up = [(h, t) for h, includes in sorted(graph.items()) for t in includes
          if floor_of(t) is not None and floor_of(h) is not None and floor_of(t) > floor_of(h)]
    missing = [(h, t) for h, includes in sorted(graph.items()) for t in includes if t not in graph]
    print(f"{sum(len(v) for v in graph.values())} arrows between {len(graph)} headers; "
          f"{len(up)} point up, {len(unplaced)} headers on no floor, {len(missing)} to no header")
    for header, target in up:
        print(f"up: {header} (floor {floor_of(header)}) includes {target} (floor {floor_of(target)})")
    for header in unplaced:
        print(f"on no floor: {header}")
    for header, target in missing:
        print(f"no such header: {header} includes {target}")
    if args.dot:
        write_dot(graph, args.dot)
    return 1 if args.check and (up or unplaced or missing) else 0


if __name__ == "__main__":
    sys.exit(main())
