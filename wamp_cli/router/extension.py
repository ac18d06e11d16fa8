"""Lengthening a leg to exactly speed x duration (paper, "Routing: Extending a Route").

A leg that arrives early (length L below the required length L* = speed x D) is lengthened by
E = L* - L, so the waypoint is reached exactly at its scheduled time; this is what lets exact
relative constraints (min == max) hold. Loops, stretches and S-bumps keep everything else of
the path in place (the rest of the leg and the visit pose do not move); the run-on moves the
visit further into the waypoint's circle:

* Loops (E >= 2 pi r): n full circles of radius r' = E / (2 pi n) >= r, tangent to the path at
  one of its poses, on either side; a full circle returns to the same pose, so it can be
  inserted anywhere (segment ends, inside lines and arcs, the leg's start and its end pose).
  n ranges over 1, 2, 4, ... up to the largest n with r' >= r (for very large E one multi-turn
  arc of radius E / (2 pi N)), so every E >= 2 pi r is reachable continuously.
* Stretches (any E): a span of the path between two of its poses P and Q is replaced by a
  Dubins word flown with a larger radius r' >= r; a word's length is continuous in r' (away
  from the radii where its turn angles wrap), so r' is bisected until the span is exactly E
  longer. This is the continuous stretch for the part of E a loop cannot take, and it needs
  no straight piece: it works on legs made of arcs, where no S-bump fits.
* S-bumps (any E < 4 pi r): on a straight piece, arcs of radius r turning alpha one way,
  2 alpha the other and alpha back replace a straight run of 4 r sin(alpha) and add
  4 r (alpha - sin(alpha)), which grows continuously from 0 (alpha -> 0) to 4 pi r (alpha -> pi);
  alpha is solved to machine precision. The bump may sit at the start, middle or end of the line,
  on either side.

* Run-on (any E, `run_on`): when the leg's end, moved E further along its final heading,
  is still inside the waypoint's circle, the leg simply flies on straight; tried first for
  E < 2 pi r, as it needs no room beside the path.

Candidate places are ranked by an estimate of the extra cost (E x the mean cost rate on the
loop's circle, or at the bump's apex); the cheapest one whose new arcs pass the exact keep-out
and map tests is used. When E is below 2 pi r and no bump or stretch fits (every one hits something), the leg
cannot be stretched: `extend` returns None and the router tries
another candidate or asks for enough time to loop.
"""

from __future__ import annotations

import math

import numpy as np

from ..geometry.dubins import WORD_TURNS, dubins_all_segments
from ..geometry.segments import Pose, Seg
from .pieces import ChainGeom, Clearance, Piece, RateField, pieces_of, rechain

TWO_PI = 2.0 * math.pi
EXACT_RTOL = 1e-12  # a leg within this (relative) of its required length needs nothing
MAX_SEPARATE_LOOPS = 64


def alpha_minus_sin(a: float) -> float:
    """a - sin(a), accurate for small a."""
    if a < 0.1:
        a2 = a * a
        return a * a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0 * (1.0 - a2 / 72.0)))
    return a - math.sin(a)


def bump_extra(alpha: float, radius: float) -> float:
    """Length an S-bump of turn alpha and radius adds over the straight run it replaces."""
    return 4.0 * radius * alpha_minus_sin(alpha)


def bump_alpha(extra: float, radius: float) -> float:
    """The alpha in (0, pi) with bump_extra(alpha, radius) == extra (0 <= extra < 4 pi r)."""
    q = extra / (4.0 * radius)
    if q <= 0.0:
        return 0.0
    if q >= math.pi:
        raise ValueError("an S-bump adds less than 4 pi r")
    a = min((6.0 * q) ** (1.0 / 3.0), math.pi)
    lo, hi = 0.0, math.pi
    for _ in range(100):
        f = alpha_minus_sin(a) - q
        if f > 0:
            hi = a
        else:
            lo = a
        d = 2.0 * math.sin(0.5 * a) ** 2  # 1 - cos a
        step = f / d if d > 0 else math.inf
        nxt = a - step
        if not (lo < nxt < hi):
            nxt = 0.5 * (lo + hi)
        if abs(nxt - a) <= 1e-16 * max(a, 1e-300):
            a = nxt
            break
        a = nxt
    return a


def _circle_rate(fld: RateField, cx: np.ndarray, cy: np.ndarray, r: np.ndarray, m: int = 8):
    ang = np.arange(m) * (TWO_PI / m)
    x = cx[..., None] + r[..., None] * np.cos(ang)
    y = cy[..., None] + r[..., None] * np.sin(ang)
    return fld.rate(x, y).mean(axis=-1)


def _split(pieces: list[Piece], i: int, u: float, insert: list[Piece]) -> list[Piece]:
    """Pieces with `insert` placed at arc length u inside piece i (u in [0, its length])."""
    k, r, ln = pieces[i]
    u = min(max(u, 0.0), ln)
    out = list(pieces[:i])
    if u > 0.0:
        out.append((k, r, u))
    out.extend(insert)
    if ln - u > 0.0:
        out.append((k, r, ln - u))
    out.extend(pieces[i + 1 :])
    return out


def _loop_counts(extra: float, radius: float) -> list[int]:
    n_max = int(math.floor(extra / (TWO_PI * radius) * (1.0 + 1e-12)))
    if n_max < 1:
        return []
    ns = {1, n_max}
    p = 2
    while p < n_max:
        ns.add(p)
        p *= 2
    return sorted(ns)


def extend(
    pieces: list[Piece],
    start: Pose,
    extra: float,
    radius: float,
    clearance: Clearance,
    fld: RateField,
    *,
    loops: bool = True,
    bumps: bool = True,
    stretches: bool = True,
    max_tries: int = 40,
) -> list[Piece] | None:
    """Pieces of the leg lengthened by exactly `extra` (None when nothing fits)."""
    segs = rechain(start, pieces)
    pieces = [(s.k, s.radius, s.length) for s in segs]
    length = sum(p[2] for p in pieces)
    if extra <= EXACT_RTOL * max(length + extra, 1.0):
        return pieces
    options: list[tuple[float, object]] = []  # (estimated cost, () -> (pieces, new segs))
    geom = ChainGeom(segs) if segs else None
    if loops:
        options += _loop_options(pieces, segs, geom, start, extra, radius, clearance, fld)
    if bumps and extra < 2.0 * TWO_PI * radius * (1.0 - 1e-12):
        options += _bump_options(pieces, segs, extra, radius, fld)
    want = length + extra
    got = _first_clear(options, clearance, want, max_tries)
    if got is None and not options and stretches and geom is not None:
        # Only when no loop or bump could be placed at all (too short for a loop, no straight
        # piece long enough for a bump): stretches cost more to find.
        got = _first_clear(_stretch_options(geom, extra, radius, fld), clearance, want, max_tries)
    return got


def run_on(pieces: list[Piece], end: Pose, extra: float, circle: tuple[float, float, float],
           slack: float, clearance: Clearance) -> list[Piece] | None:
    """The leg flown on straight for `extra` past its end pose `end`, when the new end is still
    inside `circle` (cx, cy, radius) by `slack` and the added line is clear (None otherwise)."""
    cx, cy, radius = circle
    if not radius > 0.0:
        return None
    ex, ey = end.x + extra * math.cos(end.theta), end.y + extra * math.sin(end.theta)
    if math.hypot(ex - cx, ey - cy) > radius - slack:
        return None
    if not clearance.line_ok(end.x, end.y, ex, ey):
        return None
    out = list(pieces)
    if out and out[-1][0] == 0:
        out[-1] = (0, 0.0, out[-1][2] + extra)
    else:
        out.append((0, 0.0, extra))
    return out


def _first_clear(options, clearance: Clearance, want: float, max_tries: int) -> list[Piece] | None:
    options.sort(key=lambda o: o[0])
    for _cost, make in options[:max_tries]:
        new_pieces, new_segs = make()
        if not clearance.segs_ok(new_segs):
            continue
        total = sum(p[2] for p in new_pieces)
        if abs(total - want) <= 1e-9 * max(want, 1.0):
            return new_pieces
    return None


def _loop_options(pieces, segs, geom, start: Pose, extra, radius, clearance, fld):
    ns = _loop_counts(extra, radius)
    if not ns:
        return []
    length = geom.length if geom is not None else 0.0
    # Places: every piece boundary and evenly spaced points (always includes s = 0 and s = L).
    m = int(min(48, math.ceil(length / radius) + 1)) if length > 0 else 1
    s = np.unique(np.concatenate([geom.cum if geom is not None else [0.0],
                                  np.linspace(0.0, length, m)]))
    if geom is not None:
        x, y, t = geom.at(s)
    else:
        x, y, t = np.array([start.x]), np.array([start.y]), np.array([start.theta])
    out = []
    for n in ns:
        rr = extra / (TWO_PI * n)
        if rr < radius * (1.0 - 1e-10):
            continue
        rr = max(rr, radius) if rr < radius else rr
        for k in (1, -1):
            cx = x - k * rr * np.sin(t)
            cy = y + k * rr * np.cos(t)
            inmap = clearance.circle_in_map(cx, cy, np.full_like(cx, rr))
            rate = _circle_rate(fld, cx, cy, np.full_like(cx, rr))
            loop_len = TWO_PI * rr
            ins = [(k, rr, loop_len)] * n if n <= MAX_SEPARATE_LOOPS else [(k, rr, extra)]
            for q in np.flatnonzero(inmap):

                def make(q=int(q), ins=ins, k=k, rr=rr, loop_len=loop_len):
                    circle = Seg(float(x[q]), float(y[q]), float(t[q]), loop_len, k, rr)
                    return _insert_at(pieces, geom, float(s[q]), ins), [circle]

                out.append((float(rate[q]) * extra, make))
    return out


def _insert_at(pieces, geom, s: float, ins: list[Piece]) -> list[Piece]:
    if geom is None or not pieces:
        return list(ins) + list(pieces)
    i = int(geom.index(np.array([s]))[0])
    u = s - float(geom.cum[i])
    return _split(list(pieces), i, u, ins)


def _bump_options(pieces, segs, extra, radius, fld):
    alpha = bump_alpha(extra, radius)
    if not alpha > 0.0:
        return []
    run = 4.0 * radius * math.sin(alpha)
    out = []
    for i, seg in enumerate(segs):
        if seg.k != 0 or seg.length < run * (1.0 + 1e-9):
            continue
        room = seg.length - run
        places = [0.0] if room <= 1e-9 * seg.length else [0.0, 0.5 * room, room]
        for u in places:
            bx = seg.x + u * math.cos(seg.theta)
            by = seg.y + u * math.sin(seg.theta)
            for k in (1, -1):
                arcs = [(k, radius, radius * alpha), (-k, radius, 2.0 * radius * alpha),
                        (k, radius, radius * alpha)]
                # Apex: 2r sin(a) ahead, 2r(1 - cos a) to the side.
                fwd, side = 2.0 * radius * math.sin(alpha), 2.0 * radius * (1.0 - math.cos(alpha))
                ax = bx + fwd * math.cos(seg.theta) - k * side * math.sin(seg.theta)
                ay = by + fwd * math.sin(seg.theta) + k * side * math.cos(seg.theta)
                rate = float(fld.rate(np.array([ax]), np.array([ay]))[0])

                def make(i=i, u=u, arcs=arcs, bx=bx, by=by, th=seg.theta, ln=seg.length):
                    new_pieces = list(pieces[:i])
                    if u > 0.0:
                        new_pieces.append((0, 0.0, u))
                    new_pieces += arcs
                    tail = ln - u - run
                    if tail > 0.0:
                        new_pieces.append((0, 0.0, tail))
                    new_pieces += list(pieces[i + 1 :])
                    return new_pieces, rechain(Pose(bx, by, th), arcs)

                out.append((rate * extra, make))
    return out


STRETCH_SPANS = (2.0, 4.0, 8.0)  # span lengths tried, in turn radii (and the whole leg)
STRETCH_GRID = 48  # radii sampled (geometrically, r to STRETCH_MAX_R * r) before bisection
STRETCH_MAX_R = 64.0
STRETCH_STEPS = 40


def _stretch_options(geom: ChainGeom, extra: float, radius: float, fld: RateField):
    """Spans [a, b] of the leg re-flown as a Dubins word of radius r' >= r, exactly E longer.

    All spans and words are solved together: one sampled pass over the radii finds, per span
    and word, the first bracket where the word's length passes the wanted length, and one
    vectorised root search (Illinois) narrows every bracket at once.
    """
    total = geom.length
    spans = {(0.0, total)}
    marks = [float(c) for c in geom.cum]
    spans |= {(a, b) for i, a in enumerate(marks) for b in marks[i + 1 : i + 4] if b - a > 1e-9 * total}
    for m in STRETCH_SPANS:
        m *= radius
        if m < total:
            spans |= {(total - m, total), (0.0, m), (0.5 * (total - m), 0.5 * (total + m))}
    span = np.array(sorted(spans), dtype=float)  # (S, 2)
    x0, y0, t0 = geom.at(span[:, 0])
    x1, y1, t1 = geom.at(span[:, 1])
    want = span[:, 1] - span[:, 0] + extra
    radii = radius * np.geomspace(1.0, STRETCH_MAX_R, STRETCH_GRID)
    col = (slice(None), None)
    segs = dubins_all_segments(x0[col], y0[col], t0[col], x1[col], y1[col], t1[col], radii[None, :])
    f = segs.sum(axis=-1) - want[:, None, None]  # (S, G, 6)
    ok = np.isfinite(f)
    # A word's length jumps by a full circle where one of its turn angles wraps past 2 pi:
    # such a step is no bracket of a root (the search would only pin the jump).
    with np.errstate(invalid="ignore"):
        turn = segs[..., ::2] / radii[None, :, None, None]  # (S, G, 6, 2) first and last turns
        wraps = (np.abs(np.diff(turn, axis=1)) > math.pi).any(axis=-1)  # (S, G-1, 6)
    up = ok[:, :-1] & ok[:, 1:] & (f[:, :-1] <= 0.0) & (f[:, 1:] > 0.0) & ~wraps  # (S, G-1, 6)
    has = up.any(axis=1)  # (S, 6)
    si, wi = np.nonzero(has)
    if si.size == 0:
        return []
    gi = np.argmax(up[si, :, wi], axis=1)  # first bracket
    lo, hi = radii[gi], radii[gi + 1]
    flo, fhi = f[si, gi, wi], f[si, gi + 1, wi]
    args = (x0[si], y0[si], t0[si], x1[si], y1[si], t1[si])
    side = np.zeros(si.size)
    tol = 1e-12 * np.maximum(want[si], 1.0)
    act = np.arange(si.size)  # brackets still being narrowed
    for _ in range(STRETCH_STEPS):
        # Illinois (regula falsi that halves the stale end's value): superlinear on a smooth
        # bracket, and the bracket [lo, hi] with f(lo) <= 0 < f(hi) is kept throughout.
        a_lo, a_hi, a_flo, a_fhi = lo[act], hi[act], flo[act], fhi[act]
        mid = np.clip((a_lo * a_fhi - a_hi * a_flo) / (a_fhi - a_flo), a_lo, a_hi)
        sub = tuple(v[act] for v in args)
        fm = dubins_all_segments(*sub, mid)[np.arange(act.size), wi[act]].sum(axis=-1) - want[si[act]]
        below = fm <= 0.0
        a_side = side[act]
        lo[act], flo[act] = np.where(below, mid, a_lo), np.where(below, fm, a_flo)
        hi[act] = np.where(below, a_hi, mid)
        fhi[act] = np.where(below, np.where(a_side > 0, 0.5 * a_fhi, a_fhi), fm)
        flo[act] = np.where(~below & (a_side < 0), 0.5 * flo[act], flo[act])
        side[act] = np.where(below, 1.0, -1.0)
        # Converged, or pinned at a jump of the word's length (a turn angle wrapping).
        done = (np.abs(flo[act]) <= tol[act]) | (hi[act] - lo[act] <= 1e-13 * hi[act])
        act = act[~done]
        if act.size == 0:
            break
    pieces = dubins_all_segments(*args, lo)[np.arange(si.size), wi]  # (n, 3)
    good = np.abs(pieces.sum(axis=-1) - want[si]) <= 1e-10 * np.maximum(want[si], 1.0)
    mids = 0.5 * span[si].sum(axis=1)
    mx, my, _ = geom.at(mids)
    rates = fld.rate(mx, my)
    out = []
    for n in np.flatnonzero(good):
        a, b = float(span[si[n], 0]), float(span[si[n], 1])
        rr, word = float(lo[n]), int(wi[n])
        p = Pose(float(x0[si[n]]), float(y0[si[n]]), float(t0[si[n]]))

        def make(a=a, b=b, p=p, word=word, rr=rr, lengths=pieces[n]):
            mid_pieces = [(k, rr, float(ln)) for k, ln in zip(WORD_TURNS[word], lengths, strict=True)
                          if ln > 0.0]
            new_pieces = pieces_of(geom.slice(0.0, a)) + mid_pieces + pieces_of(geom.slice(b, total))
            return new_pieces, rechain(p, mid_pieces)

        # A stretch reshapes a whole span: rank it after the loops and bumps of the same rate,
        # and prefer tight radii (a smaller detour).
        out.append((float(rates[n]) * extra * (1.25 + 0.01 * rr / radius), make))
    return out
