# The seed's four velocity pairs through the Y-junction fed through inlets at its pipes' ends
# (cases/y_junction_inlets_2d.yaml), 4 s each, beside the piston-fed sweep
# (y_junction_regime_map.yaml): the same pairs, the same flux, the same labels' rules.
case: ../y_junction_inlets_2d.yaml
label: seed Y-junction regimes, fed through inlets
points:
  - { U_oil: 0.085, U_water: 0.16 }   # case 1
  - { U_oil: 0.25, U_water: 0.20 }    # case 2
  - { U_oil: 0.65, U_water: 0.16 }    # case 4
  - { U_oil: 0.085, U_water: 1.00 }   # case 3
