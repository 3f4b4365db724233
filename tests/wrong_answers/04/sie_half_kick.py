"""Velocity Verlet's half kick borrowed into semi-implicit Euler: v + a dt / 2."""
EXERCISE = "04.semi_implicit_euler_step"
FAILS = ["velocity_kick", "position_uses_new_velocity"]
CAUSE = {"velocity_kick": r"full kick"}


def semi_implicit_euler_step(x, v, a, dt):
    v_new = v + 0.5 * a * dt
    x_new = x + v_new * dt
    return float(x_new), float(v_new)
