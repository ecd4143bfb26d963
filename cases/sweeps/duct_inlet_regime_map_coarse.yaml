# The seed's four velocity pairs over the duct fed through inlets, coarse enough for 2 CPU cores:
# duct_inlet_regime_map.yaml's points at dp = 5e-4 m (10 particles per layer) for 2 s, labelled
# every 0.25 s. docs/ducts.md has what each gives (about 50 minutes on 2 threads, one point at a time):
#   sphctl sweep cases/sweeps/duct_inlet_regime_map_coarse.yaml --watch
#   sphctl regime-map SWEEP --x U_oil --y U_water
case: ../duct_inlet_2d.yaml
label: seed duct regimes, fed through inlets, coarse
set: { particle_spacing: 5.0e-4, time.end_time: 2.0, time.output_interval: 0.25 }
points:
  - { U_oil: 0.085, U_water: 0.16 }                          # case 1
  - { U_oil: 0.25, U_water: 0.20 }                           # case 2
  - { U_oil: 0.085, U_water: 1.00, open_boundaries.spares: 1 }  # case 3 (c0 12 m/s)
  - { U_oil: 0.65, U_water: 0.16, c0: 7, open_boundaries.spares: 1 }  # case 4
