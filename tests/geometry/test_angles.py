"""Heading arithmetic: normalisation, counter-clockwise ranges, samples."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wamp_cli.geometry.angles import (
    TWO_PI,
    clip_headings_rad,
    heading_distance_to_range_deg,
    heading_in_range_deg,
    heading_offset_deg,
    norm_deg,
    norm_rad,
    range_samples_deg,
    range_width_deg,
)


@pytest.mark.parametrize(
    ("a", "want"),
    [
        (0, 0),
        (360, 0),
        (-10, 350),
        (720.5, 0.5),
        (-720, 0),
        (359.5, 359.5),
        (-1e-20, 0),
        (1e6, 280),
    ],
)
def test_norm_deg(a: float, want: float) -> None:
    got = norm_deg(a)
    assert 0.0 <= got < 360.0
    assert got == pytest.approx(want, abs=1e-9)


def test_norm_rad_scalar_and_array() -> None:
    assert norm_rad(-1e-20) == 0.0
    assert norm_rad(TWO_PI) == 0.0
    assert norm_rad(-math.pi / 2) == pytest.approx(1.5 * math.pi)
    assert isinstance(norm_rad(7.0), float)
    a = np.array([-1e-20, 0.0, TWO_PI, -math.pi, 3 * TWO_PI + 1.0, -7.0])
    r = norm_rad(a)
    assert isinstance(r, np.ndarray)
    assert np.all((r >= 0) & (r < TWO_PI))
    assert np.allclose(np.cos(r), np.cos(a)) and np.allclose(np.sin(r), np.sin(a))


@pytest.mark.parametrize(
    ("lo", "hi", "width"),
    [
        (350, 10, 20),  # wraps through 0
        (10, 10, 0),  # zero width: exactly 10 degrees
        (0, 360, 360),  # any
        (-90, 90, 180),
        (90, -90, 180),
        (10, 370, 360),  # b - a >= 360: any
        (0, 720, 360),
        (10, 369.5, 359.5),
        (370, 10, 0),
        (-10, -20, 350),
    ],
)
def test_range_width(lo: float, hi: float, width: float) -> None:
    assert range_width_deg(lo, hi) == pytest.approx(width, abs=1e-12)


@pytest.mark.parametrize(
    ("lo", "hi", "inside", "outside"),
    [
        (350, 10, [350, 355, 0, 360, 5, 10, -10, 370], [11, 349, 180, 20]),
        (10, 10, [10, 370, -350], [10.01, 9.99, 190]),
        (0, 360, [0, 90, 180, 359.999, -45], []),
        (-90, 90, [270, 0, 90, -90, 45, 300], [180, 91, 269]),
        (5, 365, [0, 4, 5, 200], []),
        (90, -90, [90, 180, 270], [0, 45, 300]),
    ],
)
def test_heading_in_range(lo: float, hi: float, inside: list[float], outside: list[float]) -> None:
    for h in inside:
        assert heading_in_range_deg(h, lo, hi), (h, lo, hi)
        assert heading_distance_to_range_deg(h, lo, hi) == pytest.approx(0.0, abs=1e-9)
    for h in outside:
        assert not heading_in_range_deg(h, lo, hi), (h, lo, hi)
        assert heading_distance_to_range_deg(h, lo, hi) > 0


def test_heading_tolerance() -> None:
    tol = 1e-3
    # Zero-width range: within tol on either side.
    assert heading_in_range_deg(10.0005, 10, 10, tol)
    assert heading_in_range_deg(9.9995, 10, 10, tol)
    assert not heading_in_range_deg(10.002, 10, 10, tol)
    assert not heading_in_range_deg(9.998, 10, 10, tol)
    # Past the counter-clockwise end, and just clockwise of the start across 0.
    assert heading_in_range_deg(90.0009, 0, 90, tol)
    assert not heading_in_range_deg(90.0011, 0, 90, tol)
    assert heading_in_range_deg(359.9995, 0, 90, tol)
    assert not heading_in_range_deg(359.99, 0, 90, tol)
    assert heading_in_range_deg(349.9995, 350, 10, tol)
    assert heading_in_range_deg(10.0005, 350, 10, tol)


def test_distance_to_range() -> None:
    assert heading_distance_to_range_deg(20, 350, 10) == pytest.approx(10)
    assert heading_distance_to_range_deg(340, 350, 10) == pytest.approx(10)
    assert heading_distance_to_range_deg(180, 350, 10) == pytest.approx(170)
    assert heading_distance_to_range_deg(190, 10, 10) == pytest.approx(180)
    assert heading_distance_to_range_deg(123, 0, 360) == 0.0
    assert heading_offset_deg(5, 350) == pytest.approx(15)


def test_in_range_against_oracle() -> None:
    """Against a direct reading of the contract: h lies on the ccw arc from lo of the width."""
    rng = np.random.default_rng(3)
    for _ in range(3000):
        lo = float(rng.uniform(-720, 720))
        hi = lo + float(rng.uniform(-400, 400))
        h = float(rng.uniform(-720, 720))
        width = 360.0 if hi - lo >= 360 else (hi - lo) % 360.0
        off = (h - lo) % 360.0
        want = width >= 360.0 or off <= width
        if min(abs(off - width), off, 360.0 - off) < 1e-6:
            continue  # too close to an end to call
        assert heading_in_range_deg(h, lo, hi) == want, (h, lo, hi)
        dist = heading_distance_to_range_deg(h, lo, hi)
        if want:
            assert dist == 0.0
        else:
            assert dist == pytest.approx(min(off - width, 360.0 - off), abs=1e-9)


@pytest.mark.parametrize(
    ("lo", "hi", "n", "want"),
    [
        (350, 10, 3, [350, 0, 10]),
        (350, 10, 1, [0]),
        (0, 360, 4, [0, 90, 180, 270]),
        (-90, 90, 3, [270, 0, 90]),
        (0, 90, 4, [0, 30, 60, 90]),
        (370, 380, 2, [10, 20]),
        (10, 10, 1, [10]),
    ],
)
def test_range_samples(lo: float, hi: float, n: int, want: list[float]) -> None:
    got = range_samples_deg(lo, hi, n)
    assert got == pytest.approx(want, abs=1e-9)


def test_range_samples_properties() -> None:
    rng = np.random.default_rng(5)
    for _ in range(300):
        lo = float(rng.uniform(-400, 400))
        hi = lo + float(rng.uniform(-100, 500))
        n = int(rng.integers(1, 9))
        got = range_samples_deg(lo, hi, n)
        width = range_width_deg(lo, hi)
        assert 1 <= len(got) <= n
        if width > 0:
            assert len(got) == n
        for h in got:
            assert 0.0 <= h < 360.0
            assert heading_in_range_deg(h, lo, hi, 1e-9)
        if n >= 2 and 0 < width < 360:
            assert got[0] == pytest.approx(norm_deg(lo), abs=1e-9)
            assert heading_offset_deg(got[-1], norm_deg(hi)) == pytest.approx(0, abs=1e-9) or (
                360 - heading_offset_deg(got[-1], norm_deg(hi)) < 1e-9
            )
    # Zero width: every sample is the one allowed heading.
    assert set(range_samples_deg(10, 10, 3)) == {10.0}


def test_clip_headings_moves_only_what_is_outside_to_the_nearer_end():
    h = np.radians([10.0, 100.0, 200.0])
    out = np.degrees(clip_headings_rad(h, np.array([0.0, 0.0, 0.0]), np.array([90.0, 90.0, 360.0])))
    assert out == pytest.approx([10.0, 90.0, 200.0])
