EXERCISE = "02.seed_step"
FAILS = ["omega_eq5", "theta_eq6_old_omega", "alpha_eq7_new_theta", "seed_printed_row"]
CAUSE = 'NEW omega'


def seed_step(theta, omega, alpha, dt, g, L):
    """One step of eqs. (5)-(7) (returns theta_new, omega_new, alpha_new)."""
    # Wrong: hands the step to the package (right if it ran: it is hidden while grading);
    # when that is refused, falls back on a guess that is wrong in every update
    from dem_edu import integrate, pendulum

    try:
        return tuple(float(v) for v in integrate.forward_euler_step(
            theta, omega, alpha, lambda x, v, t: pendulum.angular_acceleration(x, g, L),
            0.0, dt))
    except Exception:
        omega_new = omega + alpha * dt * dt
        theta_new = theta + omega_new * dt
        return theta_new, omega_new, alpha
