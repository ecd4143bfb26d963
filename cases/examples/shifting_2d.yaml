# Particle shifting (Lind et al. 2012) with its two knobs: the coefficient A of δr = -A h |v| Δt ∇C
# and the free-surface threshold on ∇·r under which a particle is left where it is. A dam break,
# where shifting keeps the lattice even behind the front.
case_format: 2
name: shifting_2d
dimensions: 2
particle_spacing: 0.02
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
fluid:
  density: 1000
  sound_speed_factor: 20
  viscosity: { artificial: { alpha: 0.02 } }
density_diffusion: { kind: fourtakas, delta: 0.1 }
shifting: { mode: ignore_boundaries, coefficient: 2, free_surface_threshold: 1.5 }
gravity: { y: -9.81 }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 0.5, y: 1.0 } }
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 2.0, y: 1.5 } }
    walls: [x_min, x_max, y_min]
time: { end_time: 0.5, output_interval: 0.05, integrator: symplectic }
