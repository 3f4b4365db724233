EXERCISE = "14.twisting_coefficients"
FAILS = ["largest_torque"]
CAUSE = "R\\*\\^2; the right power is R\\*\\^1"


def twisting_coefficients(k_o, gamma_o, mu_o, R_star):
    """Wrong: R*^2 for the sliding limit too (it has the lever only)."""
    return (k_o * R_star**2, gamma_o * R_star**2, mu_o * R_star**2)
