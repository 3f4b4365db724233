EXERCISE = "14.twisting_coefficients"
FAILS = ["spring_torque", "damping_torque"]
CAUSE = "R\\*\\^1; the right power is R\\*\\^2"


def twisting_coefficients(k_o, gamma_o, mu_o, R_star):
    """Wrong: one power of R* for every coefficient (the lever only, not the arc)."""
    return (k_o * R_star, gamma_o * R_star, mu_o * R_star)
