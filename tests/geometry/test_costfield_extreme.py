"""The cost integral at the edges of what a valid instance allows.

Sigmas from the smallest positive float to 1e9, correlations next to +-1, arcs of countless
turns and lengths up to the float range: the integral never warns, never returns NaN or a
negative number, takes bounded time, and stays accurate where accuracy is checkable (closed
forms, brute force, periodicity).
"""

from __future__ import annotations

import itertools
import math
import time
import warnings

import numpy as np
import pytest

from wamp_cli.geometry.costfield import Field
from wamp_cli.geometry.path_cost import path_integral, segment_integral
from wamp_cli.geometry.segments import Seg
from wamp_cli.model import CostField, Gaussian


def _field(base: float, *gs: tuple) -> Field:
    return Field(CostField(base=base, gaussians=tuple(
        Gaussian(center=c, height=h, sigma=s, correlation=r) for c, h, s, r in gs)))


def _dense(field: Field, seg: Seg, n: int = 1_000_001) -> float:
    s = np.linspace(0.0, seg.length, n)
    x, y, _ = seg.at(s)
    return float(np.trapezoid(field.rate(x, y), s))


SIGMAS = [5e-324, 1e-300, 1e-150, 1e-100, 1e-20, 1e-6, 1.0, 1e9]
RHOS = [0.0, 0.5, -(1 - 2**-53), 1 - 2**-53]
LENGTHS = [0.0, 1e-300, 1.0, 1e9, 1e300, 1.7e308]


def test_extreme_values_never_warn_nor_break() -> None:
    worst = 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for sx, sy, rho in itertools.product(SIGMAS, SIGMAS, RHOS):
            field = _field(1e-300, ((50.0, 50.0), 1e9, (sx, sy), rho))
            rate = field.rate(np.array([50.0, 50.0 + 1e-300, 0.0, 1e9]), np.array([50.0, 50.0, 0.0, -1e9]))
            assert np.all(np.isfinite(rate)) and rate[0] == 1e9 + 1e-300, (sx, sy, rho, rate)
            assert np.all(np.isfinite(field.qa)) and np.all(np.isfinite(field.qb)) and np.all(np.isfinite(field.qc))
            for length in LENGTHS:
                for seg in (Seg(0, 50, 0.0, length), Seg(0, 0, math.pi / 4, length), Seg(10, 10, 0.3, length),
                            Seg(50, 40, 0.0, length, 1, 10.0), Seg(50, 40, 0.0, length, -1, 1e-300),
                            Seg(50, 50, 1.0, length, 1, 5e-324), Seg(50, 50 - 1e9, 0.0, length, 1, 1e9)):
                    t0 = time.perf_counter()
                    value = segment_integral(field, seg)
                    worst = max(worst, time.perf_counter() - t0)
                    assert value >= 0.0 and not math.isnan(value), (sx, sy, rho, seg, value)
    assert worst < 0.25, f"one integral took {worst:.3f} s"


def test_line_along_a_razor_thin_ridge() -> None:
    """sigma_y = 1e-300: a line exactly on the ridge still collects h sqrt(2 pi) sigma_x."""
    field = _field(1.0, ((50.0, 50.0), 2.0, (10.0, 1e-300), 0.0))
    want = 100.0 + 2.0 * math.sqrt(2 * math.pi) * 10.0 * math.erf(5.0 / math.sqrt(2.0))
    assert segment_integral(field, Seg(0, 50, 0.0, 100.0)) == pytest.approx(want, rel=1e-12)
    # A line crossing it collects (next to) nothing, whatever its angle.
    for theta in (0.3, math.pi / 2, 2.0):
        seg = Seg(50 - 40 * math.cos(theta), 50 - 40 * math.sin(theta), theta, 80.0)
        assert segment_integral(field, seg) == pytest.approx(80.0, rel=1e-12)


@pytest.mark.parametrize("sigma", [1e-3, 1e-8, 1e-30])
@pytest.mark.parametrize("radius", [0.0, 0.5, 20.0])
def test_narrow_spike_crossed(sigma: float, radius: float) -> None:
    """A tiny isotropic spike on the path: h sqrt(2 pi) sigma, on a line and on an arc."""
    field = _field(1.0, ((30.0, 20.0), 5.0, (sigma, sigma), 0.0))
    before, length = (3.7, 9.0) if radius == 0.0 else (min(3.7, 1.8 * radius), min(9.0, 5.0 * radius))
    if radius == 0.0:
        seg = Seg(30.0 - before, 20.0, 0.0, length)
    else:  # an arc turning left (less than a full turn), through (30, 20) heading +x
        phi = -math.pi / 2 - before / radius
        cx, cy = 30.0, 20.0 + radius
        seg = Seg(cx + radius * math.cos(phi), cy + radius * math.sin(phi), phi + math.pi / 2, length, 1, radius)
    spike = 5.0 * math.sqrt(2 * math.pi) * sigma  # exact on a line; curvature adds ~(sigma / r)^2
    rel = 1e-9 + (10 * (sigma / radius) ** 2 if radius else 0.0)
    assert segment_integral(field, seg) - length == pytest.approx(spike, rel=rel)


def test_many_turns_are_one_turn_times_their_number() -> None:
    field = _field(0.5, ((10.0, 13.0), 30.0, (0.4, 1.5), 0.9), ((13.0, 10.0), 10.0, (2.0, 0.6), -0.5))
    turn = 2 * math.pi * 3.0
    one = segment_integral(field, Seg(10.0, 7.0, 0.0, turn, 1, 3.0))
    assert segment_integral(field, Seg(10.0, 7.0, 0.0, 7 * turn, 1, 3.0)) == pytest.approx(7 * one, rel=1e-12)
    huge = segment_integral(field, Seg(10.0, 7.0, 0.0, 1e300, 1, 3.0))
    assert math.isfinite(huge) and huge > 1e299 * 0.5


def test_random_arcs_against_brute_force() -> None:
    """Anisotropic, correlated Gaussians of sigma 1e-2 .. 10 on arcs of 0.1 to 2.5 turns that
    pass near the centre: the graded quadrature agrees with a million-point sum."""
    rng = np.random.default_rng(3)
    for _ in range(12):
        sigma = (10 ** rng.uniform(-2, 1), 10 ** rng.uniform(-2, 1))
        rho = float(rng.choice([0.0, rng.uniform(-0.99, 0.99)]))
        c = (float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)))
        field = _field(1e-3, (c, 10.0, sigma, rho))
        r = 10 ** rng.uniform(-1, 1)
        k = int(rng.choice([-1, 1]))
        ang, a0 = rng.uniform(0, 2 * math.pi, 2)
        cx, cy = c[0] + r * math.cos(ang) + 0.01 * rng.normal(), c[1] + r * math.sin(ang)
        seg = Seg(cx + r * math.cos(a0), cy + r * math.sin(a0), a0 + k * math.pi / 2,
                  float(rng.uniform(0.1, 2.5)) * 2 * math.pi * r, k, r)
        assert segment_integral(field, seg) == pytest.approx(_dense(field, seg), rel=1e-6), (sigma, rho, r, k)


def test_path_integral_of_astronomical_lengths() -> None:
    field = _field(1.0, ((50.0, 50.0), 3.0, (5.0, 5.0), 0.0))
    segs = [Seg(0, 50, 0.0, 1e308), Seg(0, 50, 0.0, 1e308)]
    assert path_integral(field, segs) == math.inf  # overflows honestly, never NaN
    assert path_integral(field, segs, 100.0) == pytest.approx(100.0 + 3.0 * math.sqrt(2 * math.pi) * 5.0, rel=1e-9)


def test_vectorised_line_integrals_match_segment_integral() -> None:
    rng = np.random.default_rng(5)
    for sigma, rho in (((0.3, 1.7), 0.9), ((1e-8, 1e-8), 0.0), ((10.0, 1e-300), 0.0), ((5.0, 2.0), -0.6)):
        field = _field(0.7, ((40.0, 40.0), 12.0, sigma, rho), ((60.0, 30.0), 3.0, (4.0, 4.0), 0.0))
        x0, y0 = rng.uniform(0, 100, 40), rng.uniform(0, 100, 40)
        x1, y1 = rng.uniform(0, 100, 40), rng.uniform(0, 100, 40)
        x0[:3], y0[:3], x1[:3], y1[:3] = 0.0, 40.0, 100.0, 40.0  # on the first centre's row
        x1[3], y1[3] = x0[3], y0[3]  # zero length
        got = field.line_integrals(x0, y0, x1, y1)
        for i in range(40):
            dx, dy = x1[i] - x0[i], y1[i] - y0[i]
            seg = Seg(float(x0[i]), float(y0[i]), math.atan2(dy, dx), math.hypot(dx, dy))
            assert got[i] == pytest.approx(segment_integral(field, seg), rel=1e-9, abs=1e-12), (sigma, i)


def test_smooth_arc_path_agrees_with_the_graded_quadrature() -> None:
    """Arcs against Gaussians wide enough for the equal-piece quadrature (the common case on
    real maps): it is used for every Gaussian and agrees with the per-Gaussian graded one and
    with a dense sum; narrower Gaussians are handed to the graded one."""
    from wamp_cli.geometry.arc_integral import arc_gaussian_integral, arc_smooth_integral

    rng = np.random.default_rng(11)
    used = 0
    for _ in range(60):
        gs = []
        for _ in range(int(rng.integers(1, 5))):
            sigma = (10 ** rng.uniform(-0.3, 1.5), 10 ** rng.uniform(-0.3, 1.5))
            rho = float(rng.choice([0.0, rng.uniform(-0.95, 0.95)]))
            gs.append(((float(rng.uniform(0, 20)), float(rng.uniform(0, 20))), float(rng.uniform(0.5, 20)), sigma, rho))
        field = _field(float(rng.uniform(0.1, 2.0)), *gs)
        r = 10 ** rng.uniform(-0.5, 0.5)
        k = int(rng.choice([-1, 1]))
        a0 = float(rng.uniform(0, 2 * math.pi))
        seg = Seg(float(rng.uniform(0, 20)), float(rng.uniform(0, 20)), a0,
                  float(rng.uniform(0.01, 1.3)) * 2 * math.pi * r, k, r)
        _, careful = arc_smooth_integral(field, seg, min(seg.length / r, 2 * math.pi))
        used += careful.size == 0
        graded = field.base * seg.length + sum(arc_gaussian_integral(field, i, seg, seg.length) for i in range(field.h.size))
        assert segment_integral(field, seg) == pytest.approx(graded, rel=1e-9)
        assert segment_integral(field, seg) == pytest.approx(_dense(field, seg, 200_001), rel=1e-7)
    assert used == 60
    # A spike far narrower than the turn radius is left to the graded quadrature.
    field = _field(1.0, ((10.0, 10.0), 5.0, (1e-3, 1e-3), 0.0), ((12.0, 9.0), 5.0, (8.0, 8.0), 0.0))
    seg = Seg(10.0, 9.0, 0.0, math.pi, 1, 1.0)
    _, careful = arc_smooth_integral(field, seg, math.pi)
    assert careful.tolist() == [0]
