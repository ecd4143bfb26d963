# A fast jet: a slab of water 0.1 m × 0.04 m at 10 m/s hits a wall 0.2 m ahead, no gravity.
# The flow's own speed sets c0: 15 × 10 m/s keeps the density within about 1% outside the impact.
case_format: 2
name: jet_2d
dimensions: 2
particle_spacing: 0.002
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
fluid:
  density: 1000
  sound_speed: 150
  viscosity: { artificial: { alpha: 0.1 } }
density_diffusion: { kind: fourtakas, delta: 0.1 }
fluid_blocks:
  - box: { min: { x: 0.02, y: 0.08 }, max: { x: 0.12, y: 0.12 } }
    velocity: { x: 10 }
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 0.32, y: 0.2 } }
    walls: [x_min, x_max, y_min, y_max]
time: { end_time: 0.04, output_interval: 0.005, integrator: symplectic }
stability: { max_density_error: 0.2 }
