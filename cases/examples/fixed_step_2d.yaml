# The time-stepping and EOS knobs on the quick-start dam break: a fixed step (`fixed_dt`), a
# step floor (`min_dt`), a step budget (`max_steps`), Tait's γ, the cubic spline kernel, and a
# column that starts at its rest density instead of the hydrostatic one (`hydrostatic: false`).
case_format: 2
name: fixed_step_2d
dimensions: 2
particle_spacing: 0.02
smoothing: { kernel: cubic_spline, coef_h: 1.0 }
fluid:
  density: 1000
  sound_speed_factor: 20
  gamma: 7
  viscosity: { artificial: { alpha: 0.05 } }
density_diffusion: { kind: molteni, delta: 0.1 }
gravity: { y: -9.81 }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 0.5, y: 1.0 } }
    hydrostatic: false
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 2.0, y: 1.5 } }
    walls: [x_min, x_max, y_min]
time: { end_time: 0.5, output_interval: 0.05, fixed_dt: 1.0e-4, min_dt: 1.0e-6, max_steps: 20000,
        integrator: verlet }
