# Loaded by every snakemake call on this workflow, a cluster profile included (Snakemake
# always reads the workflow's default profile), so it holds only what is right anywhere:
# a failed case does not stop the other cases, and a job a crash left half-done is rerun
# rather than refused. Cores and executors belong to the command line or a global profile.
keep-going: true
rerun-incomplete: true
