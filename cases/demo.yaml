# The default case of deploy/demo: the 2D dam break at a coarse spacing (about 5,000 fluid
# particles), one second of physical time, a frame every 0.05 s. Runs in under a minute on 2 cores.
case_format: 2
name: demo_dam_break
description: Coarse 2D dam break, the quick-start case
dimensions: 2
particle_spacing: 0.02
smoothing: { kernel: wendland_c2, coef_h: 1.0 }
fluid:
  density: 1000
  sound_speed_factor: 20
  viscosity: { artificial: { alpha: 0.02 } }
density_diffusion: { kind: fourtakas, delta: 0.1 }
gravity: { y: -9.81 }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 1, y: 2 } }
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 4, y: 3 } }
    walls: [x_min, x_max, y_min]
domain: { box: { min: { x: -0.2, y: -0.2 }, max: { x: 4.2, y: 6 } } }
time: { end_time: 1.0, output_interval: 0.05 }
stability: { max_density_error: 0.2 }
