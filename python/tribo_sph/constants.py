"""The scene's constants and the paper's numbers that the analysis compares with."""

A_CG = 0.855                        # lattice constant, um
SLIDE = 55.575                      # full sliding distance, um
PAPER_TANH = dict(a=0.1492, b=0.0781, c=0.0398, d=0.0931)
LAYERS = ["L1", "L2", "L3", "L4", "L5"]
REGIONS = ["G%d" % i for i in range(1, 9)]
TEMP_COLUMNS = LAYERS + REGIONS
MU_COLUMNS = ["step", "dist", "mu", "F_fri", "F_nor", "F_fri_spring", "F_fri_interface",
              "F_nor_spring", "F_nor_interface"]
# the paper's numbers (its section 3) that doc/results.md compares ours with
PAPER = {
    "abs_mu_50": 0.3,
    "rise_L4": {2: 12.7, 3: 15.7},
    "rise_L2": {2: 2.7, 3: 5.7},
    "case3_minus_case2_plateau": 3.0,
}
# the paper's own load: 0.1 MPa on (20 a_CG)^2 = 29.2 uN; mu = 0.3 over 55.575 um of slide
# does 0.3 * 29240 nN * 55.575 um of frictional work (fJ) ...
PAPER_WORK_FJ = 0.3 * 100.0 * (20 * A_CG) ** 2 * SLIDE
# ... while heating L4 alone by 12.7 K takes 400 particles * 5.01 pg * 450 J/(kg K) * 12.7 K
# (the particle heat capacity in fJ/K also gives "frictional work alone would heat L4 by")
L4_PARTICLES = 400
PARTICLE_HEAT_CAPACITY = 5.01e-15 * 450.0 * 1e15
PAPER_L4_HEAT_FJ = L4_PARTICLES * PARTICLE_HEAT_CAPACITY * 12.7
SIGN_NOTE = ("mu = F_fri/F_nor with F_fri = sum of x forces on L4; friction resists the +x "
             "sliding, so mu is negative; the paper's friction coefficient is |mu| (figures "
             "show -mu when the mean is negative)")
