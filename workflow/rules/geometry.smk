# Stage 1, braid-geometry (docs/pipeline.md): the stent once per stent YAML, the artery
# once per case (generated straight-arc-straight with the case's curvature, or a user
# artery from its surface mesh and centerline).


rule stent:
    input:
        config=stent_inputs,
        exe=exe("braid-geometry"),
    output:
        h5=f"{OUT}/stents/{{stent}}/stent.h5",
    params:
        yaml=lambda wildcards: STENTS[wildcards.stent],
    log:
        f"{LOGS}/stent/{{stent}}.log",
    shell:
        "{input.exe} {params.yaml} -o {output.h5} > {log} 2>&1"


rule artery:
    input:
        config=case_artery_inputs,
        exe=exe("braid-geometry"),
    output:
        h5=f"{OUT}/cases/{{case}}/artery.h5",
        mesh=f"{OUT}/cases/{{case}}/artery.stl",
    params:
        yaml=lambda wildcards: CASES[wildcards.case]["artery"],
        curvature=curvature_option,
    log:
        f"{LOGS}/artery/{{case}}.log",
    shell:
        "{input.exe} {params.yaml} {params.curvature} -o {output.h5} --mesh {output.mesh}"
        " > {log} 2>&1"
