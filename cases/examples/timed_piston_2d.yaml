# A piston that waits, pushes and stops: a wall block's `motion` with `start_time` and
# `stop_time`. The water in a closed tank rises as the piston sweeps 0.1 m of it in 0.5 s.
case_format: 2
name: timed_piston_2d
dimensions: 2
particle_spacing: 0.01
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
fluid:
  density: 1000
  sound_speed_factor: 20
  viscosity: { artificial: { alpha: 0.05 } }
density_diffusion: { kind: molteni, delta: 0.1 }
gravity: { y: -9.81 }
fluid_blocks:
  - box: { min: { x: 0.04, y: 0 }, max: { x: 1.0, y: 0.3 } }
containers:
  - inner: { min: { x: -0.2, y: 0 }, max: { x: 1.0, y: 0.8 } }
    walls: [x_max, y_min]
walls:
  - box: { min: { x: 0.0, y: 0 }, max: { x: 0.04, y: 0.6 } }    # the piston, 4 layers
    motion: { velocity: { x: 0.2 }, start_time: 0.2, stop_time: 0.7 }
time: { end_time: 1.0, output_interval: 0.05 }
