#!/bin/sh
# atlas.sbatch: a Slurm batch job running an atlas script of dps on many
# cores through MPI (dps built with ./configure --with-mpi; see the man
# page, RUNS OF SEVERAL PROCESSES).  Submit it from the directory the
# results go to:
#
#   sbatch scripts/cluster/atlas.sbatch                  # the 41 x 41 map
#   sbatch --ntasks=256 scripts/cluster/atlas.sbatch atlas-map.dps 81 map81.tsv
#
# Arguments: the script (default atlas-map.dps, found by name among the
# installed scripts), then its arguments (default: 41 cells an axis and the
# checkpoint atlas-map.tsv).  One MPI rank a core, one thread each.  Every
# rank runs the script; rank 0 deals the cells out, prints the map to the
# job's output and appends each finished cell to the checkpoint, so a job
# that hits its time limit, or loses a node, is resubmitted as it was and
# computes only the cells the checkpoint lacks (the same arguments, or the
# checkpoint is refused).  The 41 x 41 map is some 11 core-minutes: 64
# cores finish it in well under the hour asked for below.
#SBATCH --job-name=dps-atlas
#SBATCH --ntasks=64
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=dps-atlas-%j.out
set -eu
script=${1:-atlas-map.dps}
[ $# -gt 0 ] && shift
[ $# -gt 0 ] || set -- 41 atlas-map.tsv
# srun starts the ranks where Slurm's PMI is set up; mpirun (Open MPI
# built with Slurm support) reads the allocation as well
if command -v srun >/dev/null 2>&1; then
	exec srun dps "$script" "$@"
else
	exec mpirun dps "$script" "$@"
fi
