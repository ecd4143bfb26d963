# The seed's horizontal duct fed through inlets instead of periodic ends (docs/ducts.md): 2D,
# D = 10 mm, oil (840 kg/m³) over water (998 kg/m³), each entering through its half of the inlet
# section at its velocity, leaving through a zero-gradient outlet 0.3 m downstream; the particles
# that leave come back through the inlet, so the 0.3 m duct runs for as long as wanted with a
# fixed budget (about 197,000 particles, the seed's Y-junction count, at dp 1.25e-4 m: a GPU case).
# Velocities of the seed's case 1 (oil 0.085, water 0.16 m/s: smooth stratified); a sweep sets the
# pair (U_oil, U_water), and the inlets, the layers' start velocities and the sound speed follow.
# A quick look on a CPU (docs/ducts.md):
#   sphctl run --local cases/duct_inlet_2d.yaml --set particle_spacing=5e-4 --set time.end_time=0.5
case_format: 2
name: duct_inlet_2d
dimensions: 2
particle_spacing: 1.25e-4
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
parameters:
  U_oil: { value: 0.085, unit: m/s, description: "the oil's inlet velocity (the upper 5 mm)" }
  U_water: { value: 0.16, unit: m/s, description: "the water's inlet velocity (the lower 5 mm)" }
  # At least 10 sqrt(g D) = 3.1 m/s (4), and 12 times the fastest inlet above a third of a m/s.
  c0: { value: "max(4, 12 * max(U_oil, U_water))", unit: m/s }
phases:
  - name: water
    density: 998
    sound_speed: c0
    viscosity: { artificial: { alpha: 0.01 } }
  - name: oil
    density: 840
    sound_speed: c0
    viscosity: { artificial: { alpha: 0.045 } }
density_diffusion: { kind: fourtakas, delta: 0.1 }
shifting: { mode: full }
gravity: { y: -9.81 }
fluid_blocks:
  - name: water_layer
    box: { min: { x: 0, y: 0 }, max: { x: 0.3, y: 0.005 } }
    phase: 0
    velocity: { x: U_water }
  - name: oil_layer
    box: { min: { x: 0, y: 0.005 }, max: { x: 0.3, y: 0.010 } }
    phase: 1
    velocity: { x: U_oil }
containers:                     # the walls run 5 mm past both planes (the buffers are 4 dp deep)
  - name: duct
    inner: { min: { x: -0.005, y: 0 }, max: { x: 0.305, y: 0.010 } }
    walls: [y_min, y_max]
domain:
  box: { min: { x: -0.006, y: -0.003 }, max: { x: 0.306, y: 0.013 } }
open_boundaries:
  inlet_x: 0
  outlet_x: 0.3
  inlet:
    - { name: water, min: 0, max: 0.005, phase: 0, velocity: U_water }
    - { name: oil, min: 0.005, max: 0.010, phase: 1, velocity: U_oil }
time: { end_time: 4.0, output_interval: 0.1, integrator: verlet }
stability: { max_density_error: 0.05 }
flow_regime: { duct_bottom: 0, duct_top: 0.010 }
