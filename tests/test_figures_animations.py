"""The animations' data (not pixels): forward Euler's energy growth, the α > 1/2 zig-zag, the
alternating stick and slip phases; and a GIF written quickly with a few frames."""

from __future__ import annotations

import math

import numpy as np
import pytest
from matplotlib.animation import FuncAnimation
from PIL import Image

from dem_edu.figures import all_animations, all_products, generate
from dem_edu.figures import animations as A


def test_pendulum_energy_grows_as_forward_euler_predicts():
    # linearised pendulum: one step multiplies the energy by 1 + (w0 dt)^2 exactly
    dt, n = 0.05, 200
    d = A.pendulum_blowup_frames(dt, n, n_frames=21, theta0=1e-3)
    want = (1.0 + 10.0 * dt * dt) ** d.step                    # w0^2 = g/L = 10
    assert d.step[0] == 0 and d.step[-1] == n
    assert np.all(np.abs(d.energy_ratio / want - 1.0) <= 1e-4)
    assert abs(d.stability_number - math.sqrt(10.0) * dt) <= 1e-12


def test_pendulum_animation_plots_its_frames():
    anim = A.pendulum_blowup_animation(0.05, 300, n_frames=10)
    assert isinstance(anim, FuncAnimation)
    d = anim.data
    assert d.energy_ratio[-1] > 20.0                           # pumped up: over the top
    assert np.max(np.abs(d.theta)) > math.pi
    anim.draw_frame(5)
    lines = {ln.get_label(): ln for ax in anim._fig.axes for ln in ax.get_lines()}
    np.testing.assert_array_equal(lines["E/E0"].get_ydata(), d.energy_ratio[:6])
    x, y = lines["bob"].get_data()
    assert abs(x[1] - d.L * math.sin(d.theta[5])) <= 1e-12
    assert abs(y[1] + d.L * math.cos(d.theta[5])) <= 1e-12


def test_heat_zigzag_alternates_beyond_one_half():
    d = A.heat_zigzag_frames(0.6, 20)
    kx = d.x.size - 1
    gain = 1.0 - 4.0 * 0.6 * math.sin((kx - 1) * math.pi / (2 * kx)) ** 2   # von Neumann
    assert gain < -1.0 and abs(d.top_gain - gain) <= 1e-12
    c = d.top_mode
    assert np.all(np.sign(c[1:]) == -np.sign(c[:-1]))           # flips every step
    assert np.all(np.abs(c[1:] / c[:-1] - gain) <= 1e-9)        # FTCS maps the mode exactly
    dev = d.T[-1, 1:-1] - d.T_b                                 # late: a zig-zag in space
    assert np.all(dev[1:] * dev[:-1] < 0.0)
    assert np.all(np.sign(d.T[1:, 5] - d.T_b)[-6:] == -np.sign(d.T[:-1, 5] - d.T_b)[-6:])


def test_heat_below_one_half_keeps_the_maximum_principle():
    d = A.heat_zigzag_frames(0.4, 20)
    assert d.top_gain > -1.0
    assert np.all(d.T >= d.T_b - 1e-12) and np.all(d.T <= 100.0 + 1e-12)


def test_stick_slip_frames_alternate_stick_and_slip():
    v, F, k, ms, md, dt = 0.0107, 1.0, 2.0e3, 0.5, 0.4, 1.0e-3
    d = A.stick_slip_frames(v, F, k, ms, md, dt, 60)
    assert v < d.resticking_speed                               # below u*: it re-sticks
    s = d.sliding[1:]
    changes = np.count_nonzero(s[1:] != s[:-1])
    assert s.any() and (~s).any() and changes >= 6              # several stick/slip phases
    moved = np.diff(d.block)
    assert np.all(np.abs(moved[~d.sliding[1:]]) <= 1e-15)       # stuck: the block stands
    assert np.all(moved[d.sliding[1:]] > 0.0)                   # slipping: it jumps forward
    assert np.all(d.f_t <= ms * F * (1 + 1e-12))
    assert np.allclose(d.f_t[1:][d.sliding[1:]], md * F)
    fast = A.stick_slip_frames(0.1, F, k, ms, md, dt, 30)       # above u*: slides on
    first = int(np.flatnonzero(fast.sliding)[0])
    assert np.all(fast.sliding[first:])


def test_gif_is_written_quickly(tmp_path):
    anim = A.heat_zigzag_animation(0.6, 3)
    path = A.save_gif(anim, tmp_path / "z.gif", fps=5, dpi=40)
    with Image.open(path) as img:
        assert img.format == "GIF" and img.n_frames == 4
    assert not list(tmp_path.glob(".*"))


def test_gifs_stay_out_of_the_default_run(tmp_path):
    names = {p.name for p in all_products()}
    gifs = {p.name for p in all_animations()}
    assert {"pendulum_blowup.png", "heat_zigzag.png", "stick_slip_motion.png"} <= names
    assert gifs and not gifs & names and all(g.endswith(".gif") for g in gifs)
    with pytest.raises(ValueError, match="only"):
        list(generate(tmp_path, only=["no_such.gif"]))
