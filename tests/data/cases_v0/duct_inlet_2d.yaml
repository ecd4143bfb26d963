# The seed's horizontal duct fed through inlets instead of periodic ends (docs/ducts.md): 2D,
# D = 10 mm, oil (840 kg/m³) over water (998 kg/m³), each entering through its half of the inlet
# section at its velocity, leaving through a zero-gradient outlet 0.3 m downstream; the particles
# that leave come back through the inlet, so the 0.3 m duct runs for as long as wanted with a
# fixed budget (about 197,000 particles, the seed's Y-junction count, at dp 1.25e-4 m: a GPU case).
# Velocities of the seed's case 1 (oil 0.085, water 0.16 m/s: smooth stratified); set
# open_boundaries.inlet[k].velocity (and the blocks' start velocity) for the other pairs, and
# raise the sound speeds to 10 × the fastest (12 m/s for case 3's 1 m/s water).
# A quick look on a CPU (docs/ducts.md):
#   sphctl run --local cases/duct_inlet_2d.yaml --set particle_spacing=5e-4 --set time.end_time=0.5
name: duct_inlet_2d
dimensions: 2
particle_spacing: 1.25e-4
smoothing: { kernel: KERNEL_WENDLAND_C2, coef_h: 1.2 }
phases:
  - name: water
    density: 998
    sound_speed: 4              # m/s: ≥ 10 × the fastest inlet velocity (0.16) and ≥ 10 sqrt(g D) = 3.1
    viscosity: { artificial: { alpha: 0.01 } }
  - name: oil
    density: 840
    sound_speed: 4
    viscosity: { artificial: { alpha: 0.045 } }
density_diffusion: { kind: DENSITY_DIFFUSION_KIND_FOURTAKAS, delta: 0.1 }
shifting: { mode: SHIFTING_MODE_FULL }
gravity: { y: -9.81 }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 0.3, y: 0.005 } }
    phase: 0
    velocity: { x: 0.16 }
  - box: { min: { x: 0, y: 0.005 }, max: { x: 0.3, y: 0.010 } }
    phase: 1
    velocity: { x: 0.085 }
containers:                     # the walls run 5 mm past both planes (the buffers are 4 dp deep)
  - inner: { min: { x: -0.005, y: 0 }, max: { x: 0.305, y: 0.010 } }
    walls: [SIDE_Y_MIN, SIDE_Y_MAX]
domain:
  box: { min: { x: -0.006, y: -0.003 }, max: { x: 0.306, y: 0.013 } }
open_boundaries:
  inlet_x: 0
  outlet_x: 0.3
  inlet:
    - { min: 0, max: 0.005, phase: 0, velocity: 0.16 }
    - { min: 0.005, max: 0.010, phase: 1, velocity: 0.085 }
time: { end_time: 4.0, output_interval: 0.1, integrator: INTEGRATOR_VERLET }
stability: { max_density_error: 0.05 }
flow_regime: { duct_bottom: 0, duct_top: 0.010 }
