# Laminar viscosity plus the sub-particle-scale (SPS) turbulence stress (Smagorinsky model,
# Dalrymple & Rogers 2006): a periodic channel driven by a body force, faster than
# poiseuille_2d.yaml so that the eddy viscosity matters (Re ≈ 500 on the channel height).
case_format: 2
name: turbulent_channel_2d
dimensions: 2
particle_spacing: 5.0e-4
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
fluid:
  density: 1000
  sound_speed: 5                # m/s: 10 × the expected peak velocity
  viscosity:
    laminar_sps: { kinematic_viscosity: 1.0e-6, smagorinsky: 0.12, blin: 0.0066 }
gravity: { x: 0.05 }            # the driving body force, m/s²
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 0.02, y: 0.01 } }
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 0.02, y: 0.01 } }
    walls: [y_min, y_max]
domain:
  box: { min: { x: 0, y: -0.003 }, max: { x: 0.02, y: 0.013 } }
  periodic_x: true
time: { end_time: 1.0, output_interval: 0.1, integrator: symplectic }
