# 3D dam break with an obstacle: DualSPHysics' example CaseDambreak, as in docs/performance.md.
# Water 0.4 × 0.67 × 0.3 m in the corner of an open tank 1.6 × 0.67 × 0.4 m; a square column
# 0.12 × 0.12 m, 0.45 m tall, at x = 0.9, y = 0.24.
case_format: 2
name: dam_break_3d
description: 3D dam break against a square column
dimensions: 3
particle_spacing: 0.0085
smoothing: { kernel: cubic_spline, coef_h: 1.0 }
fluid:
  density: 1000
  sound_speed_factor: 20        # c0 = 20·sqrt(g·0.3 m)
  viscosity: { artificial: { alpha: 0.1 } }
density_diffusion: { kind: fourtakas, delta: 0.1 }
gravity: { z: -9.81 }
fluid_blocks:
  - box: { min: { x: 0, y: 0, z: 0 }, max: { x: 0.4, y: 0.67, z: 0.3 } }
containers:
  - inner: { min: { x: 0, y: 0, z: 0 }, max: { x: 1.6, y: 0.67, z: 0.4 } }
    walls: [x_min, x_max, y_min, y_max, z_min]
    # layers left at the default (a full kernel support). With DualSPHysics' single layer a
    # particle passes the side wall at t ≈ 0.13 s and the stability guard stops the run.
walls:
  - box: { min: { x: 0.9, y: 0.24, z: 0 }, max: { x: 1.02, y: 0.36, z: 0.45 } }
domain: { box: { min: { x: -0.1, y: -0.1, z: -0.1 }, max: { x: 1.7, y: 0.77, z: 1.2 } } }
time: { end_time: 1.0, output_interval: 0.05 }
stability: { max_density_error: 0.2 }
