# The seed's four velocity pairs over the duct fed through inlets at the case's own spacing
# (dp 1.25e-4 m, 40 particles per layer), for 2 s, labelled every 0.25 s: the span and the frames
# of duct_inlet_regime_map_coarse.yaml, so the two read side by side (docs/ducts.md). A GPU
# sweep (about 11 minutes on an H100, case 3 nearly half of it):
#   sphctl sweep cases/sweeps/duct_inlet_regime_map_2s.yaml --device cuda --watch
#   sphctl regime-map SWEEP --x U_oil --y U_water
case: ../duct_inlet_2d.yaml
label: seed duct regimes, fed through inlets, 2 s
set: { time.end_time: 2.0, time.output_interval: 0.25 }
points:
  - { U_oil: 0.085, U_water: 0.16 }                          # case 1
  - { U_oil: 0.25, U_water: 0.20 }                           # case 2
  - { U_oil: 0.085, U_water: 1.00, open_boundaries.spares: 1 }  # case 3 (c0 12 m/s)
  - { U_oil: 0.65, U_water: 0.16, c0: 7, open_boundaries.spares: 1 }  # case 4
