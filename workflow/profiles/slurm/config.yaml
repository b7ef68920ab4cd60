# Snakemake 7.21 profile for a SLURM cluster: every job of the sweep is one sbatch job
# on one node (a case never spans nodes: braid-sim uses threads, not MPI).
#
#   /usr/bin/python3 -m snakemake -s workflow/Snakefile --configfile configs/paper.yaml \
#       --profile workflow/profiles/slurm
#
# Run from the repository root, on a login node, on a filesystem the compute nodes
# share.  Keys are Snakemake's long options (docs/workflow.md "Cluster").  Adapt the
# partition/account lines and the resources to your site; threads per job are set here,
# not in the science config.
cluster: >-
  mkdir -p results/slurm &&
  sbatch --parsable --nodes=1 --ntasks=1
  --cpus-per-task={threads}
  --mem={resources.mem_mb}
  --time={resources.runtime}
  --job-name=braid-{rule}-{wildcards}
  --output=results/slurm/{rule}-%j.log
cluster-status: workflow/profiles/slurm/status.py
cluster-cancel: scancel
jobs: 100                 # jobs queued at once (the paper sweep has 7 cases)
cores: 512                # cores of all running jobs together; also caps one job's threads
max-jobs-per-second: 5
max-status-checks-per-second: 1
local-cores: 2            # the tiny rules (scene, manifest, report) run on the login node
latency-wait: 120         # shared filesystems can be slow to show a job's outputs
restart-times: 1
keep-going: true
rerun-incomplete: true
printshellcmds: true
default-resources:
  - mem_mb=2000
  - runtime=30            # minutes
set-threads:
  - sim=16                # OpenMP threads of one braid-sim run, on one node
  - crimp=16              # the shared crimp of a sweep (every case of it waits for it)
  - sdf=8
set-resources:
  - sim:mem_mb=16000
  - sim:runtime=2880      # the paper resolution: up to 2 days per case
  - crimp:mem_mb=16000
  - crimp:runtime=720
  - sdf:mem_mb=8000
  - paraview:mem_mb=8000
  - figures:mem_mb=8000
# For an account/partition, add them to `cluster:` above, e.g.
#   sbatch --parsable --account=myproject --partition=compute ...
