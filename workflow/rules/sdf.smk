# Stage 2, braid-sdf (docs/pipeline.md): the Cartesian signed distance grid of each
# case's artery wall, from the analytic tube of the centerline or from the surface mesh.


rule sdf:
    input:
        artery=f"{OUT}/cases/{{case}}/artery.h5",
        mesh=f"{OUT}/cases/{{case}}/artery.stl",
        exe=exe("braid-sdf"),
    output:
        h5=f"{OUT}/cases/{{case}}/sdf.h5",
    params:
        cell=case_sdf_cell,
        padding=config["sdf"]["padding_mm"],
        source=sdf_source,
    threads: max_threads()
    log:
        f"{LOGS}/sdf/{{case}}.log",
    shell:
        "{input.exe} {input.artery} -o {output.h5} --cell-mm {params.cell}"
        " --padding-mm {params.padding} --source {params.source} --threads {threads}"
        " > {log} 2>&1"
