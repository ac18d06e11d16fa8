"""Dubins curves: shortest forward paths of bounded curvature between two poses, vectorised.

The six candidate words (LSL, RSR, LSR, RSL, RLR, LRL) and the result that one of them is
shortest are Dubins' (1957); the closed forms follow Shkel & Lumelsky, "Classification of the
Dubins set" (Robotics and Autonomous Systems 34, 2001) and LaValle, "Planning Algorithms" (2006),
section 15.3.1. They are written here in terms of the turning circles' centres rather than the
usual (d, alpha, beta) frame: in units of the radius, each CSC word's straight piece is the outer
(LSL, RSR) or inner (LSR, RSL: length sqrt(D^2 - 4)) tangent between the two circles at centre
distance D, and each CCC word's middle circle touches both end circles, its arc being
pi + 2 acos(D / 4) (the branch longer than pi, the only one that can be optimal). All arithmetic
runs on broadcast NumPy arrays; arguments of sqrt/acos are clamped and near-full turns caused by
rounding are snapped to zero, so valid input never yields NaN.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from .segments import Pose, Seg, chain

WORDS: tuple[str, ...] = ("LSL", "RSR", "LSR", "RSL", "RLR", "LRL")
# Turn sign of each of a word's three pieces: +1 left (CCW), -1 right (CW), 0 straight.
WORD_TURNS: tuple[tuple[int, int, int], ...] = (
    (1, 0, 1),
    (-1, 0, -1),
    (1, 0, -1),
    (-1, 0, 1),
    (-1, 1, -1),
    (1, -1, 1),
)

TWO_PI = 2.0 * math.pi
_ANG_EPS = 1e-10  # turn angles within this of a full turn are rounding: snapped to 0
_DIST_EPS = 1e-10  # tolerance (in radii) on the tangency conditions of CSC / CCC words
_DROP_EPS = 1e-12  # pieces shorter than this (in radii) are dropped from `dubins_path`


@dataclass(frozen=True, slots=True)
class DubinsBatch:
    """Shortest Dubins paths for a batch of pose pairs (arrays of the broadcast shape S)."""

    length: np.ndarray  # S, total length in distance units
    word: np.ndarray  # S, int index into WORDS
    seg_lengths: np.ndarray  # S + (3,), lengths of the three pieces in distance units


def _mod2pi(a: np.ndarray) -> np.ndarray:
    """Angles in [0, 2 pi), with values within _ANG_EPS below 2 pi snapped to 0."""
    m = np.mod(a, TWO_PI)
    return np.where(m >= TWO_PI - _ANG_EPS, 0.0, m)


def _prepare(
    x0: ArrayLike,
    y0: ArrayLike,
    t0: ArrayLike,
    x1: ArrayLike,
    y1: ArrayLike,
    t1: ArrayLike,
    radius: ArrayLike,
) -> tuple[np.ndarray, ...]:
    arrs = np.broadcast_arrays(
        *(np.asarray(v, dtype=float) for v in (x0, y0, t0, x1, y1, t1, radius))
    )
    if not all(np.all(np.isfinite(a)) for a in arrs):
        raise ValueError("Dubins poses and radii must be finite")
    if np.any(arrs[6] <= 0.0):
        raise ValueError("Dubins turning radius must be positive")
    return tuple(arrs)


def _all_words_normalised(
    dx: np.ndarray, dy: np.ndarray, t0: np.ndarray, t1: np.ndarray
) -> np.ndarray:
    """(t, p, q) of all six words in units of the radius, shape S + (6, 3); inf where absent.

    The start is at the origin with heading t0, the end at (dx, dy) with heading t1.
    """
    s0, c0, s1, c1 = np.sin(t0), np.cos(t0), np.sin(t1), np.cos(t1)
    # Circle centres: left of a pose is (x - sin t, y + cos t), right is (x + sin t, y - cos t).
    ll = (dx - s1 + s0, dy + c1 - c0)  # start-left -> end-left
    rr = (dx + s1 - s0, dy - c1 + c0)  # start-right -> end-right
    lr = (dx + s1 + s0, dy - c1 - c0)  # start-left -> end-right
    rl = (dx - s1 - s0, dy + c1 + c0)  # start-right -> end-left
    d_ll, d_rr = np.hypot(*ll), np.hypot(*rr)
    d_lr, d_rl = np.hypot(*lr), np.hypot(*rl)
    # Where the two circles coincide, the tangent's direction is arbitrary: take the start heading
    # so the path is a single arc rather than a spurious extra loop.
    psi_ll = np.where(d_ll < _DIST_EPS, t0, np.arctan2(ll[1], ll[0]))
    psi_rr = np.where(d_rr < _DIST_EPS, t0, np.arctan2(rr[1], rr[0]))
    psi_lr = np.arctan2(lr[1], lr[0])
    psi_rl = np.arctan2(rl[1], rl[0])

    out = np.empty(dx.shape + (6, 3), dtype=float)

    # LSL: outer tangent parallel to the centre line.
    out[..., 0, 0] = _mod2pi(psi_ll - t0)
    out[..., 0, 1] = d_ll
    out[..., 0, 2] = _mod2pi(t1 - psi_ll)
    # RSR
    out[..., 1, 0] = _mod2pi(t0 - psi_rr)
    out[..., 1, 1] = d_rr
    out[..., 1, 2] = _mod2pi(psi_rr - t1)

    # LSR: inner tangent, heading h with centre vector = p e(h) + 2 e(h - pi/2).
    ok = d_lr >= 2.0 - _DIST_EPS
    p = np.sqrt(np.maximum((d_lr - 2.0) * (d_lr + 2.0), 0.0))
    h = psi_lr - np.arctan2(-2.0, p)
    out[..., 2, 0] = np.where(ok, _mod2pi(h - t0), np.inf)
    out[..., 2, 1] = np.where(ok, p, np.inf)
    out[..., 2, 2] = np.where(ok, _mod2pi(h - t1), np.inf)
    # RSL: centre vector = p e(h) + 2 e(h + pi/2).
    ok = d_rl >= 2.0 - _DIST_EPS
    p = np.sqrt(np.maximum((d_rl - 2.0) * (d_rl + 2.0), 0.0))
    h = psi_rl - np.arctan2(2.0, p)
    out[..., 3, 0] = np.where(ok, _mod2pi(t0 - h), np.inf)
    out[..., 3, 1] = np.where(ok, p, np.inf)
    out[..., 3, 2] = np.where(ok, _mod2pi(t1 - h), np.inf)

    # RLR: middle (left) circle at distance 2 from both right circles, on the side giving an arc
    # pi + 2g > pi, with cos g = D / 4; h1, h2 are the headings at the two contacts.
    ok = d_rr <= 4.0 + _DIST_EPS
    g = np.arccos(np.clip(d_rr / 4.0, 0.0, 1.0))
    psi = np.arctan2(rr[1], rr[0])
    h1, h2 = psi - g - 0.5 * math.pi, psi + g + 0.5 * math.pi
    out[..., 4, 0] = np.where(ok, _mod2pi(t0 - h1), np.inf)
    out[..., 4, 1] = np.where(ok, math.pi + 2.0 * g, np.inf)
    out[..., 4, 2] = np.where(ok, _mod2pi(h2 - t1), np.inf)
    # LRL: the mirror image, middle circle right.
    ok = d_ll <= 4.0 + _DIST_EPS
    g = np.arccos(np.clip(d_ll / 4.0, 0.0, 1.0))
    psi = np.arctan2(ll[1], ll[0])
    h1, h2 = psi + g + 0.5 * math.pi, psi - g - 0.5 * math.pi
    out[..., 5, 0] = np.where(ok, _mod2pi(h1 - t0), np.inf)
    out[..., 5, 1] = np.where(ok, math.pi + 2.0 * g, np.inf)
    out[..., 5, 2] = np.where(ok, _mod2pi(t1 - h2), np.inf)
    return out


def dubins_all_segments(
    x0: ArrayLike,
    y0: ArrayLike,
    t0: ArrayLike,
    x1: ArrayLike,
    y1: ArrayLike,
    t1: ArrayLike,
    radius: ArrayLike,
) -> np.ndarray:
    """Piece lengths (t, p, q) of every word, shape S + (6, 3), distance units; inf where absent.

    Headings are in radians (any range); `radius` is the turning radius, scalar or array.
    """
    x0, y0, t0, x1, y1, t1, r = _prepare(x0, y0, t0, x1, y1, t1, radius)
    segs = _all_words_normalised((x1 - x0) / r, (y1 - y0) / r, t0, t1)
    return segs * r[..., None, None]


def dubins_all_words(
    x0: ArrayLike,
    y0: ArrayLike,
    t0: ArrayLike,
    x1: ArrayLike,
    y1: ArrayLike,
    t1: ArrayLike,
    radius: ArrayLike,
) -> np.ndarray:
    """Total length of every word, shape S + (6,), in WORDS order; inf where a word is absent."""
    return dubins_all_segments(x0, y0, t0, x1, y1, t1, radius).sum(axis=-1)


def dubins_shortest(
    x0: ArrayLike,
    y0: ArrayLike,
    t0: ArrayLike,
    x1: ArrayLike,
    y1: ArrayLike,
    t1: ArrayLike,
    radius: ArrayLike,
) -> DubinsBatch:
    """Shortest Dubins path for each pose pair (ties go to the earlier word in WORDS)."""
    segs = dubins_all_segments(x0, y0, t0, x1, y1, t1, radius)
    lengths = segs.sum(axis=-1)
    word = np.argmin(lengths, axis=-1)  # LSL and RSR always exist, so the minimum is finite
    length = np.take_along_axis(lengths, word[..., None], axis=-1)[..., 0]
    seg_lengths = np.take_along_axis(segs, word[..., None, None], axis=-2)[..., 0, :]
    return DubinsBatch(length=length, word=word.astype(np.int64), seg_lengths=seg_lengths)


def _word_index(word: int | str) -> int:
    if isinstance(word, str):
        try:
            return WORDS.index(word.upper())
        except ValueError:
            raise ValueError(f"unknown Dubins word {word!r}; expected one of {WORDS}") from None
    if not 0 <= int(word) < len(WORDS):
        raise ValueError(f"Dubins word index {word} out of range 0..{len(WORDS) - 1}")
    return int(word)


def _to_segs(start: Pose, radius: float, word: int, lengths: np.ndarray) -> list[Seg]:
    pieces = [
        (k, radius, float(length))
        for k, length in zip(WORD_TURNS[word], lengths, strict=True)
        if length > _DROP_EPS * radius
    ]
    return chain(start, pieces)


def dubins_path_word(start: Pose, end: Pose, radius: float, word: int | str) -> list[Seg]:
    """Segments of the given word (name or WORDS index) from `start` to `end`, zero pieces dropped.

    Raises ValueError if the word does not exist for this pair (e.g. LSR with overlapping circles).
    """
    w = _word_index(word)
    segs = dubins_all_segments(start.x, start.y, start.theta, end.x, end.y, end.theta, radius)
    lengths = segs[w]
    if not np.all(np.isfinite(lengths)):
        raise ValueError(f"Dubins word {WORDS[w]} does not exist for {start} -> {end}")
    return _to_segs(start, float(radius), w, lengths)


def dubins_path(start: Pose, end: Pose, radius: float) -> list[Seg]:
    """Segments of the shortest Dubins path, zero pieces dropped (empty when start == end)."""
    b = dubins_shortest(start.x, start.y, start.theta, end.x, end.y, end.theta, radius)
    return _to_segs(start, float(radius), int(b.word), b.seg_lengths)
