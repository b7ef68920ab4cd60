# The sweep's figures (SPEC.md "Figures" 1-6), drawn by the analysis package's script
# (analysis/scripts/sweep_figures.py, docs/postprocessing.md) from sweep.json: the cases
# that have a curvature (the figures are curves over curvature).  manifest.json lists
# every case with its files, for the report and the tests (docs/workflow.md).


rule manifest:
    output:
        json=f"{OUT}/manifest.json",
        sweep=f"{OUT}/sweep.json",
    params:
        sweep=SWEEP,
        cases=CASES,
        stents=STENTS,
        post=config["post"],
    log:
        f"{LOGS}/manifest.log",
    script:
        "../scripts/manifest.py"


rule figures:
    input:
        sweep=f"{OUT}/sweep.json",
        summaries=case_files("summary.json"),
        posts=case_files("post.h5"),
        sims=case_files("sim.h5"),
        arteries=case_files("artery.h5"),
        script=analysis_script("sweep_figures.py"),
    output:
        directory(f"{OUT}/figures"),
    log:
        f"{LOGS}/figures.log",
    shell:
        # a sweep of user arteries only has no curvature series: an empty figures folder
        "mkdir -p {output} && if grep -q '\"post\"' {input.sweep}; then"
        f" PYTHONPATH={ANALYSIS} {PY} {{input.script}} --sweep {{input.sweep}} -o {{output}};"
        " else echo 'no case with a curvature: no sweep figures'; fi > {log} 2>&1"


# The relaxation criterion's errors (docs/performance.md §26): each case's relaxation
# frames (output.frames_at_relax_kinetic_ratio, the states a looser criterion would have
# ended in) against its final frame; a sweep whose scene writes none gets a note only.
rule relaxation:
    input:
        summaries=case_files("summary.json"),
        tables=case_files("tables"),
        script=analysis_script("relaxation.py"),
    output:
        directory(f"{OUT}/relaxation"),
    log:
        f"{LOGS}/relaxation.log",
    shell:
        f"PYTHONPATH={ANALYSIS} {PY} {{input.script}} {OUT} --out {{output}} --none-ok > {{log}} 2>&1"
