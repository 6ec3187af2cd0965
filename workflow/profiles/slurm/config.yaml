# A Snakemake 7 profile for a SLURM cluster (docs/batch.md):
#   snakemake -s workflow/Snakefile --profile workflow/profiles/slurm --config silhouettes=DIR
# Adjust the partition and account to your site. Every job runs one pair (or one subject).
slurm: true
jobs: 200
latency-wait: 60
keep-going: true
rerun-incomplete: true
default-resources:
  - slurm_partition=compute
  - runtime=20
  - mem_mb=2000
  - cpus_per_task=1
