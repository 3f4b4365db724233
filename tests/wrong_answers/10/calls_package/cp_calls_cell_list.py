EXERCISE = "10.candidate_pairs"

from dem_edu.dem import neighbors  # noqa: E402


def candidate_pairs(x, a, skin):
    """Calls the package's cell list through the Verlet list."""
    p = neighbors.verlet_list(x, a, skin).pairs
    return p.i, p.j
