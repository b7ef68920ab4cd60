scene: deployment   # placeholder for the workflow tests (mock stages)
stent: stent.h5
artery: artery.h5
sdf: sdf.h5
procedure:
  deploy_duration_s: 0.01
