EXERCISE = "07.predict_resticking_speed"
FAILS = ["resticking_speed"]
CAUSE = 'does not start from zero'


def predict_resticking_speed():
    """Wrong: one step from a relaxed spring to mu_s F, mu_s F/(k_t dt), forgetting that after a
    slip the force starts at mu_d F."""
    return 0.5 * 1.0 / (2.0e3 * 1.0e-3)
