# The seed's horizontal duct with periodic ends (Carvalho 2021, §4.2, Tables 2–3; docs/ducts.md): 2D, 1 m long
# (0.9999 m: a periodic length must be a whole number of dp, 13,332 here),
# D = 10 mm, oil (840 kg/m³) over water (998 kg/m³), each filling half, both started at uniform
# x-velocities; 5 s. This file is the seed's case 1 (oil 0.085, water 0.16 m/s: smooth stratified);
# cases/sweeps/duct_regime_map.yaml sweeps the four velocity pairs. At the seed's dp (7.5e-5 m) the duct
# holds about 1.8 million fluid particles: a GPU case (docs/ducts.md). For a quick look:
#   sphctl run --local cases/duct_periodic_2d.yaml --set particle_spacing=2.5e-4 --set L=0.1
case_format: 2
name: duct_periodic_2d
dimensions: 2
particle_spacing: 7.5e-5
parameters:
  U_oil: { value: 0.085, unit: m/s, description: "the oil layer's start velocity" }
  U_water: { value: 0.16, unit: m/s, description: "the water layer's start velocity" }
  L: { value: 0.9999, unit: m, description: "the period: a whole number of particle_spacing" }
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
phases:
  - name: water
    density: 998
    sound_speed: 12             # m/s: ≥ 10 × the fastest inlet velocity of the four cases (1 m/s)
    viscosity: { artificial: { alpha: 0.01 } }
  - name: oil
    density: 840
    sound_speed: 12
    viscosity: { artificial: { alpha: 0.045 } }
density_diffusion: { kind: fourtakas, delta: 0.1 }
shifting: { mode: full }
gravity: { y: -9.81 }
fluid_blocks:
  - name: water_layer
    box: { min: { x: 0, y: 0 }, max: { x: L, y: 0.005 } }
    phase: 0
    velocity: { x: U_water }
  - name: oil_layer
    box: { min: { x: 0, y: 0.005 }, max: { x: L, y: 0.010 } }
    phase: 1
    velocity: { x: U_oil }
containers:
  - name: duct
    inner: { min: { x: 0, y: 0 }, max: { x: L, y: 0.010 } }
    walls: [y_min, y_max]
domain:
  box: { min: { x: 0, y: -0.001 }, max: { x: L, y: 0.011 } }
  periodic_x: true
time: { end_time: 5.0, output_interval: 0.1, integrator: symplectic }
stability: { max_density_error: 0.05 }
flow_regime: { duct_bottom: 0, duct_top: 0.010 }
