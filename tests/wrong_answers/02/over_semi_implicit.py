EXERCISE = "02.over_the_top"
FAILS = ["integer_count", "energy_bound"]
CAUSE = {"integer_count": "semi-implicit"}


def steps_over_the_top(theta0, dt, g, L):
    """Wrong: theta advanced with the NEW omega (semi-implicit Euler): the bob never goes over."""
    import math

    theta, omega = theta0, 0.0
    for n in range(1, 100_001):
        omega = omega - (g / L) * math.sin(theta) * dt
        theta = theta + omega * dt
        if abs(theta) > math.pi:
            return n
    return -1
