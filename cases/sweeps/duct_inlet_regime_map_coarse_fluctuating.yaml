# The seed's four velocity pairs over the duct fed through inlets, coarse (dp 5e-4 m, 2 s), as
# duct_inlet_regime_map_coarse.yaml but with fluctuating inlets: each phase enters at
# U (1 + 0.05 n(t)), a turbulence intensity of 5 % about a central period of 0.1 s
# (docs/physics.md, "A fluctuating inlet"; docs/ducts.md has what each pair gives):
#   sphctl sweep cases/sweeps/duct_inlet_regime_map_coarse_fluctuating.yaml --watch
#   sphctl regime-map SWEEP --x U_oil --y U_water
case: ../duct_inlet_2d.yaml
label: seed duct regimes, fed through fluctuating inlets, coarse
set:
  particle_spacing: 5.0e-4
  time.end_time: 2.0
  time.output_interval: 0.25
  open_boundaries.inlet[water].fluctuation: 0.05
  open_boundaries.inlet[water].fluctuation_period: 0.1
  open_boundaries.inlet[oil].fluctuation: 0.05
  open_boundaries.inlet[oil].fluctuation_period: 0.1
points:
  - { U_oil: 0.085, U_water: 0.16 }                          # case 1
  - { U_oil: 0.25, U_water: 0.20 }                           # case 2
  - { U_oil: 0.085, U_water: 1.00, open_boundaries.spares: 1 }  # case 3 (c0 12 m/s)
  - { U_oil: 0.65, U_water: 0.16, c0: 7, open_boundaries.spares: 1 }  # case 4
