# The seed's four velocity pairs (docs/ducts.md) over the periodic duct, one job each, for a
# flow-pattern map (sphctl sweep cases/sweeps/duct_regime_map.yaml --watch; sphctl regime-map SWEEP).
# Expected: case 1 stratified smooth, 2 stratified wavy, 3 bubbly (dispersed), 4 dual continuous.
case: ../duct_periodic_2d.yaml
label: seed duct regimes
points:
  - { U_oil: 0.085, U_water: 0.16 }   # case 1
  - { U_oil: 0.25, U_water: 0.20 }    # case 2
  - { U_oil: 0.085, U_water: 1.00 }   # case 3
  - { U_oil: 0.65, U_water: 0.16 }    # case 4
