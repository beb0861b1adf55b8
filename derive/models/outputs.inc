# Response columns of the single-storey building models, eqs. (21)-(23):
# Gamma_x = u_1/delta_y, Gamma_theta = theta p/delta_y and the ductility
# demands A = |delta|/delta_y of the two outer elements.
output A1   amp   u_1/delta_y        "lateral amplitude Gamma_x, eq. (21)"
output phi1 phase u_1/delta_y        "its phase"
output A2   amp   theta*p/delta_y    "torsional amplitude Gamma_theta, eq. (21)"
output phi2 phase theta*p/delta_y    "its phase"
output A3   ductility R1             "ductility demand of element 1, eq. (23a)"
output A4   ductility R2             "ductility demand of element 2, eq. (23b)"
