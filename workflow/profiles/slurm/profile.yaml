# Every job as a SLURM job: snakemake --profile workflow/profiles/slurm
# Needs the optional extra (pip install -e '.[slurm]'), the same venv path and the project
# folder on a filesystem every node shares. On a real cluster set slurm-account (or keep
# slurm-no-account where accounts are not enforced) and slurm-partition below.
executor: slurm
jobs: 100
# a cluster without an accounting database: sacct cannot answer and the plugin would wait
# forever; squeue works everywhere
slurm-status-command: squeue
slurm-no-account: true
latency-wait: 60
# measured on this project's 2-core machine (results/benchmarks, the full study): the
# largest resident set of any job was 226 MB (reachability), the longest job 48 s (a tune
# job with two refined loops); requests are about twice the memory and six times the time
default-resources:
  mem_mb: 300
  runtime: 2
  cpus_per_task: 1
set-resources:
  aero: {mem_mb: 400}
  flight_model: {mem_mb: 400}
  tune: {mem_mb: 400, runtime: 5}
  reachability: {mem_mb: 500}
  bank_ps_figure: {mem_mb: 400}
  sensitivity_figures: {mem_mb: 400}
  state_probability_figure: {mem_mb: 400}
  worst_cases_figure: {mem_mb: 400}
