# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm; scripts/study.sh
# --slurm, or `snakemake --workflow-profile workflow/profiles/slurm`). Every rule declares its
# threads, mem_mb and runtime (minutes), which the plugin turns into sbatch's --cpus-per-task,
# --mem and --time. Set the partition and account of your cluster here or with
# SNAKEMAKE_SLURM_PARTITION / --default-resources on the command line.
executor: slurm
jobs: 50
latency-wait: 30
slurm-init-seconds-before-status-checks: 10
seconds-between-status-checks: 10
default-resources:
  mem_mb: 500
  runtime: 10
retries: 0
keep-going: true
rerun-incomplete: true
printshellcmds: false
