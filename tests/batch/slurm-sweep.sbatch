#!/bin/sh
# A Slurm job array over the rows of a cases file (doc/batch.md):
#
#   sbatch --array=1-20 --export=ALL,DESIGN=design.yaml,CASES=cases.csv,OUT=out \
#       slurm-sweep.sbatch
#
# Task N runs the cases of row N (SLURM_ARRAY_TASK_ID) and writes
# OUT/row-N.jsonl whole or not at all.  Its exit status is bendrig's: 0 when
# the row ran (whatever its checks say), 3 when its values are refused, 4 on
# a system error, so `sacct -j JOB --format=JobID,State,ExitCode` lists the
# rows to resubmit (`sbatch --array=7,12 ...`).  To test it by hand:
#   SLURM_ARRAY_TASK_ID=3 DESIGN=... CASES=... OUT=... sh slurm-sweep.sbatch
#SBATCH --job-name=bendrig-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=bendrig-sweep-%A_%a.log
set -eu
: "${BENDRIG:=bendrig}"
: "${DESIGN:?set DESIGN to the design file}"
: "${CASES:?set CASES to the cases file}"
: "${OUT:=out}"
row=${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task}
mkdir -p "$OUT"
exec "$BENDRIG" sweep "$DESIGN" --cases "$CASES" --rows "$row" -j "${SLURM_CPUS_PER_TASK:-1}" \
    -o "$OUT/row-$row.jsonl"
