#!/bin/bash
# The rough-contact slide on a cluster, as a chain of jobs within the wall-time limit: each job
# slides a further STEP um from the last job's restart file (OUT/slide.restart) and, unless the
# slide is done, submits the next.  Submit the first from a directory with rough.data and
# in.friction-rough:
#   sbatch --export=ALL,SLIDE=10,STEP=2,OUT=run1 run-cluster.sbatch
# SLIDE: the slide's length (um); STEP: the distance per job (um; choose it so that a job
# ends within the wall time: a job killed before its end writes no restart file); OUT: the
# output directory (rough.dat and contact.dump grow by each job's rows and frames, the log of
# each job is OUT/log.JOBID); P, V, NOUT: the scene's pressure (kPa), speed (m/s) and rows
# per um; EXTRA: more -var NAME VALUE pairs for the input (T0, tau, normal, ...); SCRIPT: the
# input (in.friction-rough of the submit directory).
# The layout: one MPI rank per core, one OpenMP thread each (on AMD EPYC 2 ranks ran 0.95-1.01
# of twice one rank, 2 threads of one rank 0.80-0.83: doc/performance.md, "Parallel
# efficiency"), the subdomains balanced once after the settling (balance shift).  LMP,
# LAMMPS_PLUGIN_PATH and LAMMPS_POTENTIALS as for any TRIBO-SPH run (README).  SRUN and SBATCH
# stand in for srun and sbatch (the test runs the chain with mpirun and bash).
#SBATCH --job-name=tribo-rough
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=64
#SBATCH --cpus-per-task=1
#SBATCH --time=12:00:00
set -euo pipefail
: "${SLIDE:=10}" "${STEP:=2}" "${OUT:=run}" "${P:=1e5}" "${V:=10}" "${NOUT:=25}"
: "${LMP:=lmp}" "${SRUN:=srun}" "${SBATCH:=sbatch}" "${EXTRA:=}"
: "${SCRIPT:=${SLURM_SUBMIT_DIR:-$PWD}/in.friction-rough}"
export SLIDE STEP OUT P V NOUT LMP SRUN SBATCH EXTRA SCRIPT OMP_NUM_THREADS=1
mkdir -p "$OUT"
# the distance slid so far: the last row of rough.dat (its 2nd column), 0 before the first job
done_um=$(awk '!/^#/ {d = $2} END {print d + 0}' "$OUT/rough.dat" 2>/dev/null || echo 0)
upto=$(awk -v d="$done_um" -v s="$STEP" -v t="$SLIDE" 'BEGIN {u = d + s; print (u < t) ? u : t}')
cont=no
[ -f "$OUT/slide.restart" ] && cont=yes
# shellcheck disable=SC2086
$SRUN "$LMP" -in "$SCRIPT" -var data rough.data -var out "$OUT" -var slide "$SLIDE" \
  -var upto "$upto" -var continue "$cont" -var P "$P" -var V "$V" -var nout "$NOUT" \
  -var balance shift $EXTRA -log "$OUT/log.${SLURM_JOB_ID:-$$}" -screen none
# the slide's last job writes final.dump; before it, the next job of the chain
[ -f "$OUT/final.dump" ] || $SBATCH "$0"
