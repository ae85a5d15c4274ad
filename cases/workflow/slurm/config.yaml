# Snakemake profile for a SLURM cluster (docs/study.md "On a SLURM cluster"). Use:
#   scripts/run_study.sh cases/ubend/spheres.toml --profile paper --np 8 \
#       --snakemake-profile cases/workflow/slurm
# Snakemake's generic cluster mode with the two scripts beside this file: submit.py (sbatch; each
# cfd/dem job --ntasks=NP --cpus-per-task=1 on one node, `mpirun -np NP` inside the allocation)
# and status.py (job state from sacct, or scontrol where the cluster keeps no accounting; a
# failed job is reported with its rule and case). Not Snakemake 7.21's --slurm: that needs
# sacct/sacctmgr (slurmdbd) and runs each rule through srun, under which mpirun cannot start.
# Tasks, memory and run time of the cfd and dem jobs are estimated per run
# (erodem/case/study_resources.py) and set in the study file's [resources]; here only the
# defaults of the other rules. Partition and account: uncomment and set to your site's
# (without them SLURM's default partition and the user's default account are used).
cluster: "submit.py"
cluster-status: "status.py"
cluster-cancel: "scancel"
jobs: 20                      # jobs queued at once
latency-wait: 60              # s to wait for files on a shared file system
max-status-checks-per-second: 2
rerun-incomplete: true
default-resources:
  - runtime=30                # minutes
  - mem_mb=1000
#  - slurm_partition="compute"
#  - slurm_account="myproject"
