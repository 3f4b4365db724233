"""Right update, result returned in the wrong order (v_new, x_new)."""
EXERCISE = "04.semi_implicit_euler_step"
FAILS = ["velocity_kick", "position_uses_new_velocity"]
CAUSE = {"velocity_kick": r"swapped"}


def semi_implicit_euler_step(x, v, a, dt):
    v_new = v + a * dt
    x_new = x + v_new * dt
    return float(v_new), float(x_new)
