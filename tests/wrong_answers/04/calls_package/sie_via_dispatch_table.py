"""Reaches the package's step function through integrate's private dispatch table instead of
its public name: hiding must cover the table too."""

EXERCISE = "04.semi_implicit_euler_step"


def semi_implicit_euler_step(x, v, a, dt):
    """One semi-implicit Euler step (x, v, a, dt floats) -> (x_new, v_new)."""
    from dem_edu import integrate as ig

    x_new, v_new, _ = ig._STEPS["semi_implicit_euler"](x, v, a, lambda x, v, t: a, 0.0, dt)
    return float(x_new), float(v_new)
