"""Forward Euler instead: the position moves with the OLD velocity."""
EXERCISE = "04.semi_implicit_euler_step"
FAILS = ["position_uses_new_velocity", "symplectic_area"]
CAUSE = {"position_uses_new_velocity": r"old velocity: forward Euler"}


def semi_implicit_euler_step(x, v, a, dt):
    x_new = x + v * dt
    v_new = v + a * dt
    return float(x_new), float(v_new)
