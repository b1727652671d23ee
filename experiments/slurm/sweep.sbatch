#!/bin/bash
# A study on a Slurm cluster: one MPI rank per core, rank 0 owns the result database and also
# runs cells (docs/experiments.md, "Parallelism, MPI and Slurm"). Submit from the repository root:
#   sbatch experiments/slurm/sweep.sbatch experiments/studies/pmax_sweep.toml [--quick]
# Re-submitting the same command resumes: finished cells are skipped.
#SBATCH --job-name=ssmc-sweep
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=24:00:00
#SBATCH --output=ssmc-%j.log
set -euo pipefail

study=${1:?usage: sbatch experiments/slurm/sweep.sbatch STUDY.toml [--quick]}
shift
ssmc=${SSMC:-ssmc}                 # the installed program, or SSMC=build/release/experiments/ssmc
db=${SSMC_DB:-$SLURM_SUBMIT_DIR/results.db}   # on a file system rank 0 can write (never two writers)
report=${SSMC_REPORT:-$SLURM_SUBMIT_DIR/report}

# The site's Open MPI, if it is a module (`module` is a shell function where it exists).
if command -v module > /dev/null 2>&1; then module load openmpi || true; fi
# One core per rank: no BLAS or OpenMP threads beside it.
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1

srun --mpi=pmix "$ssmc" sweep "$study" "$@" --mpi --db "$db"
"$ssmc" report --db "$db" --out "$report"
