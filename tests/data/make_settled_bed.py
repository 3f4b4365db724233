"""Writes settled_bed.npz: the positions and radii of a poured, settled, polydisperse bed (the
input of the Love-Weber test in tests/test_dem_measure.py; positions only, no expected values).

Run:  python tests/data/make_settled_bed.py   (a few minutes)

Spheres of radius 0.4-0.5 mm (uniform), density 2500 kg/m^3, placed by random sequential
addition (no overlaps) in a periodic 4.5 x 4.5 mm column between their radius and 30 mm,
poured onto a floor under gravity with a linear spring-dashpot (e = 0.2, t_c = 2e-4 s),
friction mu = 0.5 and rolling and torsion resistance mu_r = mu_o = 0.1, for 20 000 steps of
1e-5 s (falling and packing), then brought to rest with Cundall's local damping (alpha = 0.7,
the quasi-static practice: a frictional bed otherwise creeps for seconds) for 8000 steps of
4e-6 s (at 1e-5 s the damped bed of many contacts per sphere went unstable although each
contact alone is stable).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from dem_edu.contact.model import ContactModel
from dem_edu.contact.parameters import linear_from_restitution
from dem_edu.contact.tangential import RollingResistance, TangentialFriction, TorsionResistance
from dem_edu.dem.engine import Simulation
from dem_edu.dem.neighbors import Box
from dem_edu.dem.particles import particles
from dem_edu.dem.walls import Plane

A, RHO, L, N = 0.5e-3, 2500.0, 4.5e-3, 300
LOCAL_DAMPING = 0.7            # Cundall's alpha for the rest phase (and the test)
DT_POUR = 1e-5                 # t_c/20 for the pour
DT = 4e-6                      # t_c/50 for the damped rest (and the test)
MASS = 4.0 / 3.0 * math.pi * A**3 * RHO


def model() -> ContactModel:
    """The bed's contact law (also used by the test)."""
    law = linear_from_restitution(0.2, 2e-4, MASS / 2).law
    k_t = 2 / 7 * law.k
    return ContactModel(law, tangential=TangentialFriction(k=k_t, gamma=law.gamma, mu_s=0.5),
                        rolling=RollingResistance(k=k_t, gamma=law.gamma, mu_s=0.1),
                        torsion=TorsionResistance(k=k_t, gamma=law.gamma, mu_s=0.1))


def pour(seed: int = 11) -> tuple[np.ndarray, np.ndarray]:
    """Random sequential addition: (positions (N, 3) [m], radii (N,) [m]), no overlaps."""
    rng = np.random.default_rng(seed)
    a = A * rng.uniform(0.8, 1.0, N)
    x = np.empty((0, 3))
    while x.shape[0] < N:                      # set-up only: one candidate at a time
        k = x.shape[0]
        c = np.array([rng.uniform(0, L), rng.uniform(0, L), rng.uniform(a[k], 30e-3)])
        d = x - c
        d[:, :2] -= L * np.rint(d[:, :2] / L)
        if np.all(np.sum(d * d, axis=1) > (a[:k] + a[k] + 1e-5) ** 2):
            x = np.vstack([x, c])
    return x, a


def main() -> None:
    x, a = pour()
    box = Box(lo=[0, 0, 0], hi=[L, L, 1.0], periodic=[True, True, False])
    floor = [Plane((0, 0, 0), (0, 0, 1))]
    sim = Simulation(particles(x, a, density=RHO), model(), walls=floor, box=box,
                     gravity=(0, 0, -9.81), dt=DT_POUR)
    sim.step(20000)                            # the pour: falling and packing, undamped
    sim = Simulation(particles(sim.x, a, density=RHO), model(), walls=floor, box=box,
                     gravity=(0, 0, -9.81), dt=DT, allow_overlap=True,
                     local_damping=LOCAL_DAMPING)
    sim.step(8000)                             # quasi-static rest: Cundall's local damping
    ke = sim.kinetic_energy()[0] / (N * MASS * 9.81 * 2 * A)
    print(f"{sim.steps} damped steps, translational kinetic energy per sphere {ke:.3g} m g d")
    out = Path(__file__).with_name("settled_bed.npz")
    np.savez(out, x=sim.x, radius=a, box_length=L)


if __name__ == "__main__":
    main()
