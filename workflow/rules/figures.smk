# The sweep's figures (SPEC.md "Figures" 1-6), drawn by the analysis package's script
# from a manifest that lists every case and its files.


rule manifest:
    output:
        json=f"{OUT}/manifest.json",
    params:
        sweep=SWEEP,
        cases=CASES,
        stents=STENTS,
        figures=FIGURES,
        post=config["post"],
    log:
        f"{LOGS}/manifest.log",
    script:
        "../scripts/manifest.py"


rule figures:
    input:
        manifest=f"{OUT}/manifest.json",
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
        f"PYTHONPATH={ANALYSIS} {PY} {{input.script}}"
        " {input.manifest}"
        " -o {output} > {log} 2>&1"
