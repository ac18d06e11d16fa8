"""Heading arithmetic. Degrees at the file boundary, radians inside the geometry."""

from __future__ import annotations

import math

import numpy as np

TWO_PI = 2.0 * math.pi


def norm_deg(a: float) -> float:
    """A heading in degrees, normalised to [0, 360); NaN for a heading that is not finite."""
    if not math.isfinite(a):
        return math.nan
    r = math.fmod(a, 360.0)
    if r < 0:
        r += 360.0
    return 0.0 if r >= 360.0 else r


def norm_rad(a: float | np.ndarray) -> float | np.ndarray:
    """An angle in radians, normalised to [0, 2 pi)."""
    r = np.mod(a, TWO_PI)
    if isinstance(r, np.ndarray):
        r[r >= TWO_PI] = 0.0
        return r
    return 0.0 if r >= TWO_PI else float(r)


def range_width_deg(lo: float, hi: float) -> float:
    """Width of the counter-clockwise heading range [lo, hi]; 360 means any heading."""
    if hi - lo >= 360.0:
        return 360.0
    return math.fmod(math.fmod(hi - lo, 360.0) + 360.0, 360.0)


def heading_offset_deg(heading: float, lo: float) -> float:
    """How far counter-clockwise `heading` lies from `lo`, in [0, 360)."""
    return norm_deg(heading - lo)


def heading_in_range_deg(heading: float, lo: float, hi: float, tol: float = 0.0) -> bool:
    """True when `heading` lies in the counter-clockwise range [lo, hi], within `tol` degrees."""
    width = range_width_deg(lo, hi)
    if width >= 360.0:
        return True
    off = heading_offset_deg(heading, lo)
    if off <= width + tol:
        return True
    return off >= 360.0 - tol  # just clockwise of lo


def heading_distance_to_range_deg(heading: float, lo: float, hi: float) -> float:
    """Smallest rotation (degrees) that brings `heading` into the range [lo, hi]."""
    width = range_width_deg(lo, hi)
    if width >= 360.0:
        return 0.0
    off = heading_offset_deg(heading, lo)
    if off <= width:
        return 0.0
    return min(off - width, 360.0 - off)


def range_samples_deg(lo: float, hi: float, n: int) -> list[float]:
    """n headings spread over the range [lo, hi] (its ends included when n >= 2), in [0, 360)."""
    width = range_width_deg(lo, hi)
    if width >= 360.0:
        return [norm_deg(lo + 360.0 * k / n) for k in range(n)]
    if width == 0.0 or n == 1:
        return [norm_deg(lo + width / 2.0)] if n == 1 else [norm_deg(lo)]
    return [norm_deg(lo + width * k / (n - 1)) for k in range(n)]


def clip_heading_rad(h: float, lo_deg: float, hi_deg: float) -> float:
    """The heading (radians) inside the range [lo, hi] (degrees, CCW) nearest to h."""
    width = range_width_deg(lo_deg, hi_deg)
    if width >= 360.0:
        return h
    off = math.degrees(h) - lo_deg
    off = off % 360.0
    if off <= width:
        return h
    to_hi, to_lo = off - width, 360.0 - off
    return math.radians(hi_deg if to_hi <= to_lo else lo_deg)


def clip_headings_rad(h: np.ndarray, lo_deg: np.ndarray, width_deg: np.ndarray) -> np.ndarray:
    """`clip_heading_rad` over arrays: each heading h (radians) moved to the nearer end of its
    range when outside it; a range is its counter-clockwise start `lo_deg` and its width
    (`range_width_deg`; 360: any heading)."""
    off = np.mod(np.degrees(h) - lo_deg, 360.0)
    inside = (width_deg >= 360.0) | (off <= width_deg)
    to_hi, to_lo = off - width_deg, 360.0 - off
    end = np.where(to_hi <= to_lo, lo_deg + width_deg, lo_deg)
    return np.where(inside, h, np.radians(end))
