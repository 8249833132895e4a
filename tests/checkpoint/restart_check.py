#!/usr/bin/env python3
"""Checkpoint and restart, bit for bit: runs a scene once without stopping
and once stopped part-way (by --stop-set, e.g. an earlier Time/End time, with
a checkpoint every --interval s of simulated time, or by SIGTERM, which writes a checkpoint
before it exits), restarts the stopped run from its newest checkpoint in its
own output directory, and compares every file of the two output directories
(checkpoints/ aside): the same names and the same bytes. Prints the files
and bytes compared; fails if a file is missing, extra or different, or if
fewer than --min-files were compared.

  restart_check.py --work DIR [--interval T --stop-set KEY=VALUE | --signal --after K]
      [--min-files M] -- COMMAND...   (COMMAND: [mpirun -np R] fracas FILE.prm [--set ...])
"""
import argparse
import filecmp
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from signal_ranks import signal_ranks  # noqa: E402

failures = []


def check(ok, message):
    print(("PASS: " if ok else "FAIL: ") + message)
    if not ok:
        failures.append(message)


def run(command, log_name):
    with open(log_name, "w") as log:
        code = subprocess.call(command, stdout=log, stderr=subprocess.STDOUT)
    return code, open(log_name).read()


def stop_by_signal(command, log_name, after, timeout=600):
    """Starts the run and sends SIGTERM once its log has `after` progress lines."""
    log = open(log_name, "w")
    process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)
    start = time.monotonic()
    while time.monotonic() - start < timeout and process.poll() is None:
        if len(re.findall(r"^t = ", open(log_name).read(), re.M)) >= after:
            break
        time.sleep(0.05)
    alive = process.poll() is None
    signal_ranks(process, command, signal.SIGTERM)
    code = process.wait(timeout=120)
    log.close()
    check(alive, f"the run was alive after {after} progress lines when signalled")
    return code, open(log_name).read()


def tree(directory):
    files = []
    for root, dirs, names in os.walk(directory):
        dirs[:] = [d for d in dirs if d != "checkpoints"]
        files += [os.path.relpath(os.path.join(root, n), directory) for n in names]
    return sorted(files)


def refusals(args, command):
    """A checkpoint of another rank count, mesh or parameter set, a truncated
    one and a file that is not a checkpoint: each restart must end with exit
    code 1 and a message that names the reason, never run."""
    base = os.path.join(args.work, "base")
    every = ["--set", f"Checkpoint/Interval={args.interval}"]
    stop = [x for entry in args.stop_set for x in ("--set", entry)]
    code, log = run(command + every + stop + ["--output", base], base + ".log")
    found = sorted(glob.glob(os.path.join(base, "checkpoints", "checkpoint-*.h5")))
    check(code == 0 and len(found) > 0, f"the run wrote a checkpoint (exit {code}, {len(found)} files)")
    if failures:
        sys.exit(1)
    good = found[-1]
    truncated = os.path.join(args.work, "truncated.h5")
    data = open(good, "rb").read()
    open(truncated, "wb").write(data[: len(data) // 2])
    foreign = os.path.join(args.work, "foreign.h5")
    shutil.copy(os.path.join(base, "statistics.csv"), foreign)
    serial = command[command.index(next(c for c in command if c.endswith("fracas"))):]
    cases = [("truncated", command + ["--restart", truncated], r"Cannot restart from .*truncated\.h5: "
              r"(not an HDF5 file|incomplete|.*damaged)"),
             ("not a checkpoint", command + ["--restart", foreign], r"Cannot restart from .*foreign\.h5: not an HDF5 file"),
             ("another parameter", command + ["--set", args.changed, "--restart", good],
              r"Cannot restart from .*: it was written with .* = .*, this run has "),
             # The mesh's parameters differ, so they name it first; the mesh
             # hash (cells' coordinates) guards what no parameter shows (a
             # mesh file changed on disk).
             ("another mesh", command + ["--set", args.other_mesh, "--restart", good],
              r"Cannot restart from .*: (it was written for another mesh or partition|it was written with Mesh/)")]
    if serial != command:
        cases.append(("another rank count", serial + ["--restart", good],
                      r"Cannot restart from .*: written on \d+ rank\(s\), this run has 1"))
    for name, case, pattern in cases:
        out = os.path.join(args.work, name.replace(" ", "-"))
        code, log = run(case + ["--output", out], out + ".log")
        message = re.search(pattern, log)
        check(code == 1 and message is not None and "Restarted from" not in log,
              f"{name}: refused with exit 1 and <{message.group(0) if message else log.strip()[-200:]}>")
    print(f"checked {len(cases)} refused restarts")
    sys.exit(1 if failures else 0)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--work", required=True)
    parser.add_argument("--interval", help="Checkpoint/Interval [s] (with --stop-set)")
    parser.add_argument("--stop-set", action="append", default=[],
                        help="the stopped run's --set (e.g. Time/End time=4), with --interval")
    parser.add_argument("--signal", action="store_true", help="stop the run by SIGTERM instead")
    parser.add_argument("--after", type=int, default=3, help="progress lines before SIGTERM")
    parser.add_argument("--min-files", type=int, default=3)
    parser.add_argument("--refusals", action="store_true",
                        help="check the refused restarts instead (--changed, --other-mesh: --set lists)")
    parser.add_argument("--changed", required="--refusals" in sys.argv, help="KEY=VALUE: another parameter")
    parser.add_argument("--other-mesh", required="--refusals" in sys.argv, help="KEY=VALUE: another mesh")
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    if args.refusals:
        refusals(args, command)
    full, stopped = os.path.join(args.work, "full"), os.path.join(args.work, "restarted")
    every = ["--set", f"Checkpoint/Interval={args.interval}"] if args.interval else []

    code, _ = run(command + every + ["--output", full], full + ".log")
    check(code == 0, f"the run without a stop ended with 0 (got {code})")

    if args.signal:
        code, log = stop_by_signal(command + ["--output", stopped], stopped + ".log", args.after)
        check(code == 128 + 15, f"the signalled run exited with 143 (got {code})")
    else:
        stop = [x for entry in args.stop_set for x in ("--set", entry)]
        code, log = run(command + every + stop + ["--output", stopped], stopped + ".log")
        check(code == 0, f"the run stopped early ({', '.join(args.stop_set)}) ended with 0 (got {code})")
    written = re.findall(r"^Checkpoint: (\S+) \(t = (\S+) s, step (\d+)\)", log, re.M)
    found = sorted(glob.glob(os.path.join(stopped, "checkpoints", "checkpoint-*.h5")))
    check(len(written) > 0 and len(found) > 0,
          f"the stopped run wrote a checkpoint ({len(written)} announced, {len(found)} on disk)")
    if failures:
        sys.exit(1)
    newest = found[-1]
    print(f"restarting from {newest} (the stopped run announced: {written[-1]})")
    code, log = run(command + every + ["--restart", newest, "--output", stopped], stopped + "-restart.log")
    check(code == 0 and re.search(r"^Restarted from .* at t = ", log, re.M) is not None,
          f"the restart ran to the end (exit {code})")

    a, b = tree(full), tree(stopped)
    check(a == b, f"both output directories hold the same {len(a)} files"
          + ("" if a == b else f" (only without a stop: {sorted(set(a) - set(b))[:5]}, "
                               f"only restarted: {sorted(set(b) - set(a))[:5]})"))
    same, size, different = 0, 0, []
    for name in sorted(set(a) & set(b)):
        if filecmp.cmp(os.path.join(full, name), os.path.join(stopped, name), shallow=False):
            same += 1
            size += os.path.getsize(os.path.join(full, name))
        else:
            different.append(name)
    print(f"compared {same + len(different)} files, {size} bytes identical")
    check(not different, f"every file is the same bytes ({len(different)} differ: {different[:5]})")
    check(same >= args.min_files, f"at least {args.min_files} files compared (got {same})")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
