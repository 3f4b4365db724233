EXERCISE = "02.over_the_top"
FAILS = ["energy_bound"]
CAUSE = {"energy_bound": "horizontal"}


def steps_over_the_top(theta0, dt, g, L):
    """Wrong: stops when the rod is horizontal, |theta| > pi/2, not at the top."""
    import math

    theta, omega = theta0, 0.0
    for n in range(1, 100_001):
        theta, omega = theta + omega * dt, omega - (g / L) * math.sin(theta) * dt
        if abs(theta) > math.pi / 2:
            return n
    return -1
