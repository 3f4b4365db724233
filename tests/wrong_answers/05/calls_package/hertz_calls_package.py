EXERCISE = "05.hertz_peak"

from dem_edu.contact.parameters import hertz_impact, pair_properties  # noqa: E402


def hertz_peak(radius, density, youngs, poisson, v):
    """Only calls the package's pair properties and Hertz impact theory."""
    pair = pair_properties(radius, density, youngs=youngs, poisson=poisson)
    th = hertz_impact(pair.E_star, pair.R_star, pair.m_star, v)
    return th.delta_max, th.f_max, th.t_c
