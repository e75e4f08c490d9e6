# Snakemake profile for a SLURM cluster (Snakemake >= 8 with the SLURM executor plugin):
#
#   pip install ".[cluster]"
#   snakemake --workflow-profile profiles/slurm --config profile=paper
#
# Verified on a one-node SLURM 22.05 by profiles/slurm/test/run-local-cluster (see README.md).
#
# Every Chapter 2 sweep point (results/ch2/sweep/{sweep}/{index}.npz), EnKF case and Table 2.4 case is its own
# job, so the paper profile's sweeps run in parallel across nodes. Edit the account/partition
# below for your site. Nothing downloads at run time: install the package (pip install .) in
# the environment the jobs see.
executor: slurm
jobs: 50
latency-wait: 60
retries: 1
default-resources:
  slurm_account: "your_account"
  slurm_partition: "your_partition"
  runtime: 60          # minutes per job
  mem_mb: 4000
  cpus_per_task: 1
set-resources:
  ch2_case:            # 2500-member EnKF cases (paper profile): minutes on one core
    runtime: 120
    mem_mb: 8000
  ch2_sweep_point:     # 2500 members (paper profile), up to 32 h of orbit or 961 measurement times
    runtime: 90
    mem_mb: 8000
  ch2_table2_4_case:   # Table 2.4 EnKF cases (paper profile: 10000 members, up to 20 h of orbit): minutes each
    runtime: 60
    mem_mb: 8000
