# Deployment scene for the quick (CI) sweep: the reduced 12-wire stent, mass-scaled.
# Keys and units: docs/deployment.md.  Paths are relative to this file; the workflow
# passes --stent/--artery/--sdf on the command line.
scene: deployment
stent: ../../results/quick/stent.h5
artery: ../../results/quick/cases/k0/artery.h5
sdf: ../../results/quick/cases/k0/sdf.h5
catheter:
  initial_diameter_mm: 5.0      # paper
  crimped_diameter_mm: 0.7      # paper
  tip_flare_length_mm: 1.0      # choice: the tip opens over 1 mm (no release impulse)
  tip_margin_mm: 0.2
procedure:                      # choice (not in the paper); quasi-static check: kinetic/strain history
  crimp_duration_s: 0.04
  bend_duration_s: 0.03
  deploy_duration_s: 0.05
  relax_max_s: 0.2               # a bound: the runs end at the criterion below, with damping_mass real after 0.055-0.094 s (quick), 0.080 s (paper, kappa 0.094) (docs/performance.md §24.1, §25)
  relax_real_kinetic_ratio: 1.0e-6  # kinetic energy at the real masses / strain energy; within 0.5 % of 1e-7 (paper,
                                    #   kappa 0.094) and 1.1 % (quick): docs/performance.md §26.3
contact:
  wire_wire: {mu_stick: 0.8, restitution: 0.1, stiffness_fraction: 0.01}   # paper
  artery: {mu_stick: 0.1, restitution: 0.1, stiffness_fraction: 0.01}      # paper
  catheter: {mu_stick: 0.01, restitution: 0.1, stiffness_fraction: 0.01}   # paper
solver:
  mass_scaling: 100             # choice, measured in the benchmarks (docs/deployment.md)
  sphere_radius_mm: 0.2         # choice: l/2 of the 0.4 mm elements (rotational inertia J = 2/5 m r^2;
                                #   docs/performance.md: 1.4x fewer steps, QoIs at kappa = 0 within 1 %)
  integrator:
    mode: adaptive
    tolerance: 1.0e-3
    psi_per_s: 100              # paper
    damping_mass: real          # the paper's C = psi M on the real masses (psi / mass_scaling on the scaled
                                #   ones): against the real mass, bending energy -2.2 / -4.2 % at kappa 0.094 / 0
                                #   instead of +9.3 / -13.6 % with psi on the scaled masses (docs/performance.md §25)
output:
  frames_at_deployment_percent: [0, 25, 50, 75, 100]
  frames_at_relax_kinetic_ratio: [1.0e-5, 3.0e-6]   # where those criteria would have stopped: results/<sweep>/relaxation/
  history_every_steps: 500
  checkpoint_every_wall_s: 120
