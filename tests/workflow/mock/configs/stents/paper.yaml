kind: stent   # placeholder for the workflow tests (mock stages)
n_wires: 12
