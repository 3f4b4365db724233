EXERCISE = "10.candidate_pairs"

from dem_edu.dem.neighbors import brute_force_pairs  # noqa: E402


def candidate_pairs(x, a, skin):
    """Calls the package's brute force."""
    p = brute_force_pairs(x, a, skin)
    return p.i, p.j
