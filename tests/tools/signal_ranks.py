"""Signalling a run as a batch scheduler does (shared by the test scripts)."""
import os
import subprocess

LAUNCHERS = ("mpirun", "mpiexec", "orterun")


def signal_ranks(process, command, number):
    """Sends signal @p number to every rank of @p process (started from
    @p command): to the launcher's children when the command starts with
    mpirun (Open MPI's mpirun, signalled itself, does not forward SIGTERM:
    it kills its job after a short grace time), else to the process."""
    ranks = []
    if os.path.basename(command[0]) in LAUNCHERS:
        ranks = subprocess.run(["pgrep", "-P", str(process.pid)], capture_output=True, text=True).stdout.split()
    for pid in ranks or [str(process.pid)]:
        os.kill(int(pid), number)
