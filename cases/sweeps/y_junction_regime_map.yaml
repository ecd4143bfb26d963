# The seed's four velocity pairs through the Y-junction, 4 s each (Carvalho 2021, §4.3; expected:
# 1 stratified smooth, 2 stratified wavy, 3 bubbly, 4 dual continuous). The base case works out
# each pair's reservoirs, pistons and sound speed from U_oil and U_water. Case 3 runs last.
case: ../y_junction_2d.yaml
label: seed Y-junction regimes
points:
  - { U_oil: 0.085, U_water: 0.16 }   # case 1
  - { U_oil: 0.25, U_water: 0.20 }    # case 2
  - { U_oil: 0.65, U_water: 0.16 }    # case 4
  - { U_oil: 0.085, U_water: 1.00 }   # case 3
