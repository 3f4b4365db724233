EXERCISE = "02.over_the_top"
FAILS = ["integer_count"]
CAUSE = {"integer_count": "count of steps"}


def steps_over_the_top(theta0, dt, g, L):
    """Wrong: returns the time t = n dt [s] at which it goes over, not the step count."""
    import math

    theta, omega = theta0, 0.0
    for n in range(1, 100_001):
        theta, omega = theta + omega * dt, omega - (g / L) * math.sin(theta) * dt
        if abs(theta) > math.pi:
            return n * dt
    return -1
