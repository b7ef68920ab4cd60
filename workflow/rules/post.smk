# Stage 4, braid-post (docs/pipeline.md): cross-sections, flatness, diameters, energy
# bins and summary.json per case; and the ParaView files of every frame (a VTU per frame
# and a .pvd series; the artery wall is the case's artery.stl, which ParaView opens).


rule post:
    input:
        sim=f"{OUT}/cases/{{case}}/sim.h5",
        artery=f"{OUT}/cases/{{case}}/artery.h5",
        stent=case_stent_h5,
        exe=exe("braid-post"),
    output:
        h5=f"{OUT}/cases/{{case}}/post.h5",
        summary=f"{OUT}/cases/{{case}}/summary.json",
        tables=directory(f"{OUT}/cases/{{case}}/tables"),
    params:
        spacing=config["post"]["station_spacing_mm"],
        bin=config["post"]["bin_mm"],
        ends=post_end_contacts,
    log:
        f"{LOGS}/post/{{case}}.log",
    shell:
        "{input.exe} {input.sim} {input.artery} -o {output.h5} --summary {output.summary}"
        " --csv-dir {output.tables} --station-spacing-mm {params.spacing}"
        " --bin-mm {params.bin} {params.ends} > {log} 2>&1"


rule paraview:
    input:
        sim=f"{OUT}/cases/{{case}}/sim.h5",
        post=f"{OUT}/cases/{{case}}/post.h5",
        script=analysis_script("export_paraview.py"),
    output:
        directory(f"{OUT}/cases/{{case}}/paraview"),
    log:
        f"{LOGS}/paraview/{{case}}.log",
    shell:
        f"PYTHONPATH={ANALYSIS} {PY} {{input.script}}"
        " {input.sim} --post {input.post} -o {output} > {log} 2>&1"
