#!/usr/bin/python3
"""Snakemake --cluster-status for SLURM: print running, success or failed for a job id
(from `sbatch --parsable`).  Uses sacct, and scontrol while sacct has no record yet.
A job SLURM killed (time limit, out of memory, node failure) is reported failed, so
Snakemake resubmits it (restart-times) instead of waiting for its outputs forever."""

import subprocess
import sys

RUNNING = {"PENDING", "RUNNING", "REQUEUED", "RESIZING", "SUSPENDED", "CONFIGURING",
           "COMPLETING", "STAGE_OUT", "SIGNALING", "REQUEUE_HOLD", "REQUEUE_FED"}


def state(jobid):
    jobid = jobid.split(";")[0].strip()  # --parsable prints "id" or "id;cluster"
    try:
        out = subprocess.run(["sacct", "-j", jobid, "-X", "-n", "-P", "-o", "State"],
                             capture_output=True, text=True, timeout=60).stdout.split()
        if out:
            return out[0].split()[0].rstrip("+")
        out = subprocess.run(["scontrol", "-o", "show", "job", jobid],
                             capture_output=True, text=True, timeout=60).stdout
        for field in out.split():
            if field.startswith("JobState="):
                return field.split("=", 1)[1]
    except (OSError, subprocess.SubprocessError):
        pass
    return "PENDING"  # not known yet: ask again later


def main(jobid):
    s = state(jobid)
    print("success" if s == "COMPLETED" else "running" if s in RUNNING else "failed")


if __name__ == "__main__":
    main(sys.argv[1])
