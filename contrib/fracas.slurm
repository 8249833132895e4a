#!/bin/bash
# A fracas run under Slurm that survives its wall-time limit: Slurm sends
# SIGTERM 5 minutes before the limit (--signal), fracas stops at a step every
# rank agrees on and writes a checkpoint (Checkpoint/On signal, the default),
# and this script resubmits itself to continue from the newest checkpoint
# until the run has reached its end time. Rank count: a restart must use the
# rank count that wrote the checkpoint, so keep --ntasks fixed for a run.
#
# Memory (measured on the case study, `Memory:' line of every run's log):
# rank 0 builds the serial mesh and partitions it, about 2.5 kB per cell of
# the whole mesh at its peak; every rank then holds about 1.5 kB per cell it
# owns. For the case study at h = R_0 / 10 (2.3e5 cells) that is 0.6 GB on
# rank 0; for 1e6 cells, 2.5 GB on rank 0 and 1.5 GB per million owned cells
# elsewhere. The kernel streams about 400 (glue) to 670 (every interface
# breakable) bytes per element-step; ranks of 5e4 to 2e5 cells each keep the
# ghost exchange small against the cell pass
# (benchmarks/kernel-throughput).
#
# Usage: sbatch contrib/fracas.slurm SCENE.prm OUTPUT_DIR [--set ...]
#   e.g. sbatch --ntasks=16 contrib/fracas.slurm prm/case-study/z2km-S1.0-damage.prm runs/z2km-S1.0-damage
# Set FRACAS to the executable (default: build/fracas of the submit directory).
#SBATCH --job-name=fracas
#SBATCH --ntasks=8
#SBATCH --mem-per-cpu=2G
#SBATCH --time=02:00:00
#SBATCH --signal=B:TERM@300
#SBATCH --output=%x-%j.log
#SBATCH --open-mode=append
set -euo pipefail
scene=$1
output=$2
shift 2
fracas=${FRACAS:-$SLURM_SUBMIT_DIR/build/fracas}
restart=()
newest=$(ls -1 "$output"/checkpoints/checkpoint-*.h5 2>/dev/null | sort -t- -k2 -n | tail -1 || true)
if [ -n "$newest" ]; then
  restart=(--restart "$newest")
  echo "fracas.slurm: continuing from $newest"
fi
# A checkpoint every hour of wall time as well, so that a node failure
# loses at most an hour.
srun --kill-on-bad-exit=1 "$fracas" "$scene" --output "$output" \
  --set "Checkpoint/Wall time interval=3600" "$@" "${restart[@]}" &
pid=$!
trap 'kill -TERM $pid' TERM
set +e
wait $pid
status=$?
# A trapped SIGTERM interrupts the first wait: wait for fracas itself.
if [ $status -gt 128 ] && kill -0 $pid 2>/dev/null; then
  wait $pid
  status=$?
fi
set -e
# 143: stopped by SIGTERM with a checkpoint written; resubmit to continue.
if [ "$status" -eq 143 ]; then
  echo "fracas.slurm: stopped before the time limit; resubmitting"
  sbatch --ntasks="$SLURM_NTASKS" "$0" "$scene" "$output" "$@"
  exit 0
fi
exit "$status"
