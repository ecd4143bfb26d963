# Particle shifting (Lind et al. 2012) with its two knobs: the coefficient A of δr = -A h |v| Δt ∇C
# and the free-surface threshold on ∇·r under which a particle is left where it is. A dam break,
# where shifting keeps the lattice even behind the front.
name: shifting_2d
dimensions: 2
particle_spacing: 0.02
smoothing: { kernel: KERNEL_WENDLAND_C2, coef_h: 1.2 }
fluid:
  density: 1000
  sound_speed_factor: 20
  viscosity: { artificial: { alpha: 0.02 } }
density_diffusion: { kind: DENSITY_DIFFUSION_KIND_FOURTAKAS, delta: 0.1 }
shifting: { mode: SHIFTING_MODE_IGNORE_BOUNDARIES, coefficient: 2, free_surface_threshold: 1.5 }
gravity: { y: -9.81 }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 0.5, y: 1.0 } }
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 2.0, y: 1.5 } }
    walls: [SIDE_X_MIN, SIDE_X_MAX, SIDE_Y_MIN]
time: { end_time: 0.5, output_interval: 0.05, integrator: INTEGRATOR_SYMPLECTIC }
