kind: artery   # placeholder for the workflow tests (mock stages)
curvature_per_mm: 0.0
