"""The cost field and the path cost integral, against brute force and closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wamp_cli.geometry.costfield import Field
from wamp_cli.geometry.path_cost import path_cost, path_integral, segment_integral
from wamp_cli.geometry.segments import Pose, Seg, chain
from wamp_cli.model import CostField, Gaussian

N_BRUTE = 200_000


def _field(
    base: float, *gs: tuple[tuple[float, float], float, tuple[float, float], float]
) -> Field:
    return Field(
        CostField(
            base=base,
            gaussians=tuple(
                Gaussian(center=c, height=h, sigma=s, correlation=rho) for c, h, s, rho in gs
            ),
        )
    )


def _rate_oracle(cost: CostField, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """FORMATS.md, read literally."""
    out = np.full(np.broadcast(x, y).shape, cost.base, dtype=float)
    for g in cost.gaussians:
        sx, sy = g.sigma
        rho = g.correlation
        dx = x - g.center[0]
        dy = y - g.center[1]
        q = (dx**2 / sx**2 - 2 * rho * dx * dy / (sx * sy) + dy**2 / sy**2) / (1 - rho**2)
        out = out + g.height * np.exp(-q / 2)
    return out


def _points(seg: Seg, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Positions along a segment from the contract's definitions (not Seg.at)."""
    if seg.k == 0:
        return seg.x + s * math.cos(seg.theta), seg.y + s * math.sin(seg.theta)
    r = seg.radius
    if seg.k > 0:
        cx, cy = seg.x - r * math.sin(seg.theta), seg.y + r * math.cos(seg.theta)
    else:
        cx, cy = seg.x + r * math.sin(seg.theta), seg.y - r * math.cos(seg.theta)
    phi = math.atan2(seg.y - cy, seg.x - cx) + seg.k * s / r
    return cx + r * np.cos(phi), cy + r * np.sin(phi)


def _brute(field: Field, seg: Seg, upto: float | None = None, n: int = N_BRUTE) -> float:
    """Midpoint sum of the rate over [0, upto] with n samples."""
    length = seg.length if upto is None else min(max(upto, 0.0), seg.length)
    h = length / n
    s = (np.arange(n) + 0.5) * h
    x, y = _points(seg, s)
    return float(field.rate(x, y).sum() * h)


NARROW = ((30.0, 20.0), 50.0, (0.5, 2.0), 0.9)  # rho = 0.9, smallest principal sd ~ 0.21
NARROW_NEG = ((30.0, 20.0), 40.0, (0.3, 1.0), -0.9)
SPOT = ((30.0, 20.0), 80.0, (0.08, 0.08), 0.0)


def _through(point: tuple[float, float], theta: float, before: float, length: float) -> Seg:
    return Seg(
        point[0] - before * math.cos(theta), point[1] - before * math.sin(theta), theta, length
    )


def _arc_through(
    point: tuple[float, float], k: int, r: float, theta_at: float, before: float, length: float
) -> Seg:
    """An arc of radius r turning k that passes `point` with heading `theta_at`, `before` after its start."""
    theta0 = theta_at - k * before / r
    # Walk back along the circle from `point`.
    tmp = Seg(point[0], point[1], theta_at, 0.0, k, r)
    cx, cy = tmp.center()
    phi = math.atan2(point[1] - cy, point[0] - cx) - k * before / r
    return Seg(cx + r * math.cos(phi), cy + r * math.sin(phi), theta0, length, k, r)


@pytest.mark.parametrize("g", [NARROW, NARROW_NEG, SPOT], ids=["rho0.9", "rho-0.9", "spot"])
@pytest.mark.parametrize("theta", [0.0, 0.5, 1.3, 2.9])
def test_line_through_narrow_gaussian(g, theta: float) -> None:
    field = _field(0.01, g)
    seg = _through(g[0], theta, 7.3, 20.0)
    assert segment_integral(field, seg) == pytest.approx(_brute(field, seg), rel=1e-6)


@pytest.mark.parametrize("g", [NARROW, NARROW_NEG, SPOT], ids=["rho0.9", "rho-0.9", "spot"])
@pytest.mark.parametrize("k", [1, -1], ids=["left", "right"])
@pytest.mark.parametrize("r", [0.7, 3.0, 25.0])
def test_arc_through_narrow_gaussian(g, k: int, r: float) -> None:
    field = _field(0.01, g)
    seg = _arc_through(g[0], k, r, 0.8, before=min(4.0, 2.5 * r), length=min(12.0, 5.5 * r))
    # The construction really passes through the centre.
    d = np.hypot(
        *(np.array(_points(seg, np.linspace(0, seg.length, 20001))) - np.array(g[0])[:, None])
    )
    assert d.min() < 1e-3
    assert segment_integral(field, seg) == pytest.approx(_brute(field, seg), rel=1e-6)


def test_arc_more_than_a_full_turn_several_gaussians() -> None:
    field = _field(
        0.5,
        ((10.0, 10.0), 30.0, (0.4, 1.5), 0.9),
        ((13.0, 10.0), 10.0, (2.0, 0.6), -0.5),
        ((10.0, 13.0), 5.0, (1.0, 1.0), 0.0),
        ((50.0, 50.0), 0.0, (1.0, 1.0), 0.0),  # height 0: no effect
    )
    seg = Seg(10.0, 7.0, 0.0, 2.3 * 2 * math.pi * 3.0, 1, 3.0)
    assert segment_integral(field, seg) == pytest.approx(_brute(field, seg), rel=1e-6)


def test_closed_form_line_through_centre() -> None:
    """A long line through the centre of a Gaussian: h sqrt(2 pi / u' S^-1 u) plus base * L."""
    sx, sy, rho, h = 0.3, 1.7, 0.9, 12.0
    field = _field(1.0, ((40.0, 40.0), h, (sx, sy), rho))
    cov = np.array([[sx * sx, rho * sx * sy], [rho * sx * sy, sy * sy]])
    inv = np.linalg.inv(cov)
    for theta in np.linspace(0, math.pi, 7):
        u = np.array([math.cos(theta), math.sin(theta)])
        seg = _through((40.0, 40.0), float(theta), 30.0, 60.0)
        want = 60.0 + h * math.sqrt(2 * math.pi / float(u @ inv @ u))
        assert segment_integral(field, seg) == pytest.approx(want, rel=1e-9)


@pytest.mark.parametrize("k", [0, 1, -1])
def test_upto_inside_a_segment(k: int) -> None:
    field = _field(0.2, NARROW)
    seg = (
        _through(NARROW[0], 0.4, 5.0, 14.0)
        if k == 0
        else _arc_through(NARROW[0], k, 4.0, 0.4, before=5.0, length=14.0)
    )
    for upto in (0.3, 4.9, 5.0, 5.1, 9.0, 13.99):
        assert segment_integral(field, seg, upto) == pytest.approx(
            _brute(field, seg, upto), rel=1e-6
        )
    full = segment_integral(field, seg)
    assert segment_integral(field, seg, 14.0) == full
    assert segment_integral(field, seg, 1e9) == full
    assert segment_integral(field, seg, None) == full
    assert segment_integral(field, seg, 0.0) == 0.0
    assert segment_integral(field, seg, -3.0) == 0.0
    # Monotone in upto (the rate is positive).
    vals = [segment_integral(field, seg, u) for u in np.linspace(0, 14, 30)]
    assert all(b > a for a, b in zip(vals, vals[1:], strict=False))


def test_upto_across_segments_and_path_cost() -> None:
    field = _field(0.3, NARROW, ((20.0, 25.0), 15.0, (1.0, 0.4), -0.6))
    segs = chain(
        Pose(24.0, 16.0, 0.6),
        [(0, 0.0, 4.0), (1, 3.0, 6.0), (0, 0.0, 0.0), (-1, 2.0, 9.0), (0, 0.0, 5.0)],
    )
    lengths = [s.length for s in segs]
    per_seg = [_brute(field, s) for s in segs]
    total = sum(per_seg)
    assert path_integral(field, segs) == pytest.approx(total, rel=1e-6)
    assert path_integral(field, segs, None) == path_integral(field, segs)
    cum = np.cumsum([0.0] + lengths)
    for upto in (0.0, 2.0, 4.0, 7.5, cum[2], cum[3] + 1e-9, 15.0, 21.0, cum[-1], cum[-1] + 50):
        want = 0.0
        for j, seg in enumerate(segs):
            if upto > cum[j]:
                want += per_seg[j] if upto >= cum[j + 1] else _brute(field, seg, upto - cum[j])
        got = path_integral(field, segs, upto)
        assert got == pytest.approx(want, rel=1e-6, abs=1e-12)
        assert path_cost(field, segs, 7.0, upto) == pytest.approx(got / 7.0, rel=1e-15)
    assert path_integral(field, [], 5.0) == 0.0
    assert path_cost(field, segs, 2.0) == pytest.approx(total / 2.0, rel=1e-6)


def test_uniform_field_exact() -> None:
    for field in (_field(2.5), _field(2.5, ((5.0, 5.0), 0.0, (1.0, 1.0), 0.5))):
        assert field.uniform
        assert field.max_rate() == 2.5
        for seg in (
            Seg(0, 0, 0.3, 7.25),
            Seg(1, 1, 2.0, 13.5, 1, 2.0),
            Seg(1, 1, 2.0, 13.5, -1, 0.1),
        ):
            assert segment_integral(field, seg) == 2.5 * seg.length
            assert segment_integral(field, seg, 3.0) == 2.5 * 3.0
        segs = chain(Pose(0, 0, 0), [(0, 0.0, 2.0), (1, 1.0, 3.0), (-1, 1.0, 4.0)])
        assert path_integral(field, segs) == 2.5 * 9.0
        assert path_integral(field, segs, 6.0) == 2.5 * 6.0
        assert path_cost(field, segs, 4.0, 6.0) == 2.5 * 6.0 / 4.0


def test_rate_against_formula() -> None:
    rng = np.random.default_rng(7)
    cost = CostField(
        base=0.7,
        gaussians=tuple(
            Gaussian(
                center=(float(rng.uniform(0, 100)), float(rng.uniform(0, 100))),
                height=float(rng.uniform(0, 30)),
                sigma=(float(rng.uniform(0.5, 20)), float(rng.uniform(0.5, 20))),
                correlation=float(rng.uniform(-0.95, 0.95)),
            )
            for _ in range(6)
        )
        + (Gaussian(center=(50, 50), height=0, sigma=3),),
    )
    field = Field(cost)
    x = rng.uniform(-10, 110, 2000)
    y = rng.uniform(-10, 110, 2000)
    assert np.allclose(field.rate(x, y), _rate_oracle(cost, x, y), rtol=1e-12, atol=0)
    # Scalar formula point by point, including the centres themselves.
    for g in cost.gaussians:
        px, py = g.center
        want = cost.base + sum(
            h.height
            * math.exp(
                -(
                    (px - h.center[0]) ** 2 / h.sigma[0] ** 2
                    - 2
                    * h.correlation
                    * (px - h.center[0])
                    * (py - h.center[1])
                    / (h.sigma[0] * h.sigma[1])
                    + (py - h.center[1]) ** 2 / h.sigma[1] ** 2
                )
                / (2 * (1 - h.correlation**2))
            )
            for h in cost.gaussians
        )
        assert float(field.rate(px, py)) == pytest.approx(want, rel=1e-12)
    # Broadcasting.
    assert field.rate(x[:5, None], y[None, :4]).shape == (5, 4)
    assert field.max_rate() == pytest.approx(0.7 + sum(g.height for g in cost.gaussians))
    assert not field.uniform


def test_correlation_orients_the_ridge() -> None:
    """rho > 0 makes the field higher along the +45 degree diagonal than along -45."""
    field = _field(1e-9, ((0.0, 0.0), 1.0, (1.0, 1.0), 0.8))
    up = float(field.rate(1.0, 1.0))
    down = float(field.rate(1.0, -1.0))
    assert up == pytest.approx(math.exp(-1 / 1.8) + 1e-9)
    assert down == pytest.approx(math.exp(-1 / 0.2) + 1e-9)


@pytest.mark.parametrize("one_minus_rho", [1e-6, 1e-9, 1e-13])
def test_rate_along_the_ridge_of_an_almost_singular_gaussian(one_minus_rho: float) -> None:
    # Along the ridge (dx = dy, sigmas 1) of a correlation rho, q = 2 t^2 / (1 + rho) exactly;
    # the quadratic form qa dx^2 + qb dx dy + qc dy^2 cancels there down to 1 - rho^2 of its
    # terms, so an almost singular Gaussian needs the principal-axes formula.
    rho = 1.0 - one_minus_rho
    field = _field(1.0, ((0.0, 0.0), 5.0, (1.0, 1.0), rho))
    t = np.linspace(-2.0, 2.0, 41)
    want = 1.0 + 5.0 * np.exp(-0.5 * 2.0 * t * t / (1.0 + rho))
    np.testing.assert_allclose(field.rate(t, t), want, rtol=1e-12)


def test_integrals_are_remembered_per_cost_field_and_only_for_it():
    """`segment_integral` keeps what it computed for the latest cost field: the same segment
    gives the same value from the memo, and another field never reads the first one's."""
    seg = Seg(1.0, 2.0, 0.3, 4.0, 1, 2.5)
    one = CostField(base=1.0, gaussians=(Gaussian(center=(3.0, 3.0), height=2.0, sigma=(1.0, 1.5)),))
    two = CostField(base=1.0, gaussians=(Gaussian(center=(3.0, 3.0), height=5.0, sigma=(1.0, 1.5)),))
    first = segment_integral(Field(one), seg)
    assert segment_integral(Field(one), seg) == first  # a new Field of an equal field shares it
    other = segment_integral(Field(two), seg)
    assert other > first
    assert segment_integral(Field(one), seg) == first  # and back again
    assert segment_integral(Field(one), seg, upto=2.0) < first  # a part is another entry
