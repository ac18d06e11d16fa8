"""Dubins curves: shortest forward paths of bounded curvature between two poses, vectorised.

The six candidate words (LSL, RSR, LSR, RSL, RLR, LRL) and the result that one of them is
shortest are Dubins' (1957); the closed forms follow Shkel & Lumelsky, "Classification of the
Dubins set" (Robotics and Autonomous Systems 34, 2001) and LaValle, "Planning Algorithms" (2006),
section 15.3.1. They are written here in terms of the turning circles' centres rather than the
usual (d, alpha, beta) frame: in units of the radius, each CSC word's straight piece is the outer
(LSL, RSR) or inner (LSR, RSL: length sqrt(D^2 - 4)) tangent between the two circles at centre
distance D, and each CCC word's middle circle touches both end circles, its arc being
pi + 2 acos(D / 4) (the branch longer than pi, the only one that can be optimal). Inputs are
broadcast NumPy arrays; the words are computed pair by pair in a loop compiled with Numba;
arguments of sqrt/acos are clamped and near-full turns caused by rounding are snapped to zero,
so valid input never yields NaN.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..compiled import kernel
from .arrays import flat_contiguous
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


def _prepare(
    x0: ArrayLike,
    y0: ArrayLike,
    t0: ArrayLike,
    x1: ArrayLike,
    y1: ArrayLike,
    t1: ArrayLike,
    radius: ArrayLike,
) -> tuple[np.ndarray, ...]:
    """Offsets in radii, headings and radius as arrays, checked, *not* broadcast to a common
    shape (NumPy's arithmetic does that; the sines and cosines of a heading shared by many
    pairs are then taken once), and the broadcast shape."""
    r = np.asarray(radius, dtype=float)
    t0 = np.asarray(t0, dtype=float)
    t1 = np.asarray(t1, dtype=float)
    if (r <= 0.0).any():
        raise ValueError("Dubins turning radius must be positive")
    dx = (np.asarray(x1, dtype=float) - np.asarray(x0, dtype=float)) / r
    dy = (np.asarray(y1, dtype=float) - np.asarray(y0, dtype=float)) / r
    if not (np.isfinite(dx).all() and np.isfinite(dy).all() and np.isfinite(t0).all()
            and np.isfinite(t1).all() and np.isfinite(r).all()):
        raise ValueError("Dubins poses and radii must be finite")
    shape = np.broadcast_shapes(dx.shape, dy.shape, t0.shape, t1.shape, r.shape)
    return dx, dy, t0, t1, r, shape


_HALF_PI = 0.5 * math.pi


def _all_words_normalised(
    dx: np.ndarray, dy: np.ndarray, t0: np.ndarray, t1: np.ndarray, shape: tuple[int, ...] | None = None
) -> np.ndarray:
    """(t, p, q) of all six words in units of the radius, shape S + (6, 3); inf where absent.

    The start is at the origin with heading t0, the end at (dx, dy) with heading t1 (arrays
    broadcasting to S, by default their broadcast shape). The sines and cosines of the headings
    are taken here, once per distinct heading (many pairs share one); the rest runs pair by pair
    in `_words`, compiled (the router calls this thousands of times on a few hundred pairs,
    where the sixty-odd NumPy operations of an array version cost more than the arithmetic:
    the router took 19% less CPU time with the compiled loop).
    """
    if shape is None:
        shape = np.broadcast_shapes(np.shape(dx), np.shape(dy), np.shape(t0), np.shape(t1))
    t0 = np.asarray(t0, dtype=float)
    t1 = np.asarray(t1, dtype=float)
    # Contiguous and writeable, copied only where needed (broadcast views are read-only, and
    # Numba compiles a read-only array as another type).
    flat = [flat_contiguous(np.asarray(a, dtype=float), shape)
            for a in (dx, dy, t0, t1, np.sin(t0), np.cos(t0), np.sin(t1), np.cos(t1))]
    out = np.empty(shape + (6, 3))
    _words(*flat, out.reshape(-1, 6, 3))
    return out


@kernel
def _turn(a: float) -> float:
    """A turn angle folded into [0, 2 pi); within _ANG_EPS of a full turn is rounding: 0."""
    a = a - TWO_PI * math.floor(a / TWO_PI)
    return 0.0 if (a >= TWO_PI - _ANG_EPS or a < 0.0) else a


@kernel
def _words(dx, dy, t0, t1, s0, c0, s1, c1, out):
    """All six words of each pair k (arrays of one length; out (n, 6, 3)), as documented above.

    Circle centres: left of a pose is (x - sin t, y + cos t), right is (x + sin t, y - cos t);
    the vectors v between them are start-left -> end-left (ll), right -> right (rr),
    left -> right (lr) and right -> left (rl).
    """
    inf = np.inf
    for k in range(dx.size):
        x, y, h0, h1 = dx[k], dy[k], t0[k], t1[k]
        sa, ca, sb, cb = s0[k], c0[k], s1[k], c1[k]
        vx_ll, vy_ll = x - sb + sa, y + cb - ca
        vx_rr, vy_rr = x + sb - sa, y - cb + ca
        vx_lr, vy_lr = x + sb + sa, y - cb - ca
        vx_rl, vy_rl = x - sb - sa, y + cb + ca
        d_ll, d_rr = math.hypot(vx_ll, vy_ll), math.hypot(vx_rr, vy_rr)
        d_lr, d_rl = math.hypot(vx_lr, vy_lr), math.hypot(vx_rl, vy_rl)
        p_l, p_r = math.atan2(vy_ll, vx_ll), math.atan2(vy_rr, vx_rr)
        # Where the two circles coincide, the tangent's direction is arbitrary: take the start
        # heading so the path is a single arc rather than a spurious extra loop.
        psi_ll = h0 if d_ll < _DIST_EPS else p_l
        psi_rr = h0 if d_rr < _DIST_EPS else p_r
        # LSR, RSL: inner tangents of length sqrt(D^2 - 4), headings h.
        q_lr = math.sqrt(max((d_lr - 2.0) * (d_lr + 2.0), 0.0))
        q_rl = math.sqrt(max((d_rl - 2.0) * (d_rl + 2.0), 0.0))
        h_lr = math.atan2(vy_lr, vx_lr) - math.atan2(-2.0, q_lr)
        h_rl = math.atan2(vy_rl, vx_rl) - math.atan2(2.0, q_rl)
        # RLR (on the right circles), LRL (on the left ones): the middle circle touches both end
        # circles on the side giving an arc pi + 2g > pi, with cos g = D / 4.
        g_r = math.acos(min(max(d_rr / 4.0, 0.0), 1.0))
        g_l = math.acos(min(max(d_ll / 4.0, 0.0), 1.0))
        o = out[k]
        o[0, 0], o[0, 1], o[0, 2] = _turn(psi_ll - h0), d_ll, _turn(h1 - psi_ll)  # LSL
        o[1, 0], o[1, 1], o[1, 2] = _turn(h0 - psi_rr), d_rr, _turn(psi_rr - h1)  # RSR
        o[2, 0], o[2, 1], o[2, 2] = _turn(h_lr - h0), q_lr, _turn(h_lr - h1)  # LSR
        o[3, 0], o[3, 1], o[3, 2] = _turn(h0 - h_rl), q_rl, _turn(h1 - h_rl)  # RSL
        o[4, 0] = _turn(h0 - (p_r - g_r - _HALF_PI))  # RLR
        o[4, 1] = math.pi + 2.0 * g_r
        o[4, 2] = _turn((p_r + g_r + _HALF_PI) - h1)
        o[5, 0] = _turn((p_l + g_l + _HALF_PI) - h0)  # LRL
        o[5, 1] = math.pi + 2.0 * g_l
        o[5, 2] = _turn(h1 - (p_l - g_l - _HALF_PI))
        # Absent words: inner tangents need D >= 2, the CCC words D <= 4.
        for w, absent in ((2, d_lr < 2.0 - _DIST_EPS), (3, d_rl < 2.0 - _DIST_EPS),
                          (4, d_rr > 4.0 + _DIST_EPS), (5, d_ll > 4.0 + _DIST_EPS)):
            if absent:
                o[w, 0] = o[w, 1] = o[w, 2] = inf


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
    dx, dy, t0, t1, r, shape = _prepare(x0, y0, t0, x1, y1, t1, radius)
    segs = _all_words_normalised(dx, dy, t0, t1, shape)
    segs *= r[..., None, None]
    return segs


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


# The compiled loop of `_all_words_normalised` (offsets in radii, headings and their sines and
# cosines, one pair per index; out (n, 6, 3)), for other compiled loops that need Dubins
# curves one at a time (`timetable.turns`).
words_into = _words

KERNELS = (_words, _turn)


def warm() -> None:
    """Compile (or load) the Dubins words on one pose pair."""
    dubins_all_segments(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0)
