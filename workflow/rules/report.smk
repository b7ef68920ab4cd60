# results/<sweep>/report.html: the figures, a table of every case's summary.json and the
# provenance (config, executable and package versions, git commit).  Snakemake's own
# --report needs the internet (it downloads a licence file), hence this rule.


rule report:
    input:
        manifest=f"{OUT}/manifest.json",
        figures=f"{OUT}/figures",
        relaxation=f"{OUT}/relaxation",
        bench_figures=[f"{OUT}/bench/figures"] if BENCH_TESTS else [],
        summaries=case_files("summary.json"),
        paraview=case_files("paraview"),
        benchmarks=[f"{OUT}/benchmarks/sim/{c}.tsv" for c in CASES],
        exes=[exe(n) for n in ("braid-geometry", "braid-sdf", "braid-sim", "braid-post")],
    output:
        html=f"{OUT}/report.html",
    params:
        config=config,
        configfiles=workflow.configfiles,
        repo=str(REPO),
    log:
        f"{LOGS}/report.log",
    script:
        "../scripts/report.py"
