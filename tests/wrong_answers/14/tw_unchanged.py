EXERCISE = "14.twisting_coefficients"
FAILS = ["spring_torque", "damping_torque", "largest_torque"]
CAUSE = "R\\*\\^0"


def twisting_coefficients(k_o, gamma_o, mu_o, R_star):
    """Wrong: dem_edu's numbers passed to LAMMPS unchanged (as rolling allows)."""
    return (k_o, gamma_o, mu_o)
