# The soil and the building's slenderness: Table 1's soil inputs and the
# storey height, for the models on a flexible foundation (R = 1).
input h-ratio        4      (0, inf)   "h1/R, slenderness of the building"
input chi            100    (0, inf)   "2 pi V_s/(h1 w_x), soil stiffness (Table 1)"
input nu             0.33   [0, 0.5)   "Poisson ratio of the soil"
input density-ratio  0.15   (0, inf)   "M1/(pi R^2 h1 rho), mass density ratio"
const h1      [L]        = h_ratio          "storey height (R = 1)"
