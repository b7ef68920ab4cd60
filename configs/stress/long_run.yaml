# Stress: a long run: 0.3 s of relaxation after deployment (20x the others).
scene: deployment
stent: stent.h5            # scripts/stress.sh passes --stent/--artery/--sdf
artery: artery.h5
sdf: sdf.h5
catheter: {initial_diameter_mm: 5.0, crimped_diameter_mm: 0.7}
procedure: {crimp_duration_s: 0.01, bend_duration_s: 0.002, deploy_duration_s: 0.015, relax_max_s: 0.3, relax_real_kinetic_ratio: 1.0e-15}
contact:
  wire_wire: {mu_stick: 0.8, restitution: 0.1, stiffness_fraction: 0.01}
  artery: {mu_stick: 0.1, restitution: 0.1, stiffness_fraction: 0.01}
  catheter: {mu_stick: 0.01, restitution: 0.1, stiffness_fraction: 0.01}
solver:
  mass_scaling: 1000
  integrator: {tolerance: 1.0e-3, stability_factor: 0.8}
output: {history_every_steps: 50}
