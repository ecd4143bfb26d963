# The seed's four velocity pairs (docs/ducts.md) over the duct fed through inlets, one job each, for
# a flow-pattern map (sphctl sweep cases/sweeps/duct_inlet_regime_map.yaml --watch; sphctl
# regime-map SWEEP). Each point sets its pair (U_oil, U_water: the map's axes); the base case puts
# it on the inlet bands and the layers' start velocity, with the sound speed c0. Cases 3
# and 4 take the most spares (1: room for the duct to fill with either phase): with the default
# 0.3, case 3 ran out of water at 0.39 s (particle_budget) as its fast water layer thickened.
# Expected: case 1 stratified smooth, 2 stratified wavy, 3 bubbly (dispersed), 4 dual continuous.
# At the case's dp (1.25e-4 m, 270,000 slots) each point is a GPU job: case 1 ran its 4 s in
# 203 s on an H100; case 3, at c0 = 12 m/s, takes about 3 times the steps.
case: ../duct_inlet_2d.yaml
label: seed duct regimes, fed through inlets
points:
  - { U_oil: 0.085, U_water: 0.16 }                          # case 1
  - { U_oil: 0.25, U_water: 0.20 }                           # case 2
  - { U_oil: 0.085, U_water: 1.00, open_boundaries.spares: 1 }  # case 3 (c0 12 m/s)
  - { U_oil: 0.65, U_water: 0.16, c0: 7, open_boundaries.spares: 1 }  # case 4
