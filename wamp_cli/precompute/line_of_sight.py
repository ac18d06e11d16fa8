"""The line-of-sight correction of the pre-computation's grid estimates.

An 8-way grid path overestimates the straight line it stands for by up to 8% (octile metric).
`geometric_paths` finds what can really be flown from every node to every waypoint: the
straight segment where it is clear of the keep-outs, else the Euclidean shortest path around
them (a visibility graph), each with its exact cost integral; `correct` merges that with the
grid's fastest and cheapest paths (see its rules).
"""

from __future__ import annotations

import math

import numpy as np

from ..geometry.costfield import Field
from ..model import Instance
from ..stages import SQRT2, Grid
from .searches import graph_search

# Worst ratio of an 8-way grid path to the straight line it stands for (direction 22.5 deg).
OCTILE_MAX = math.sqrt(4.0 - 2.0 * SQRT2)




def halfplanes(keepouts, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Inward unit normals (T, 3, 2) and offsets (T, 3): inside <=> n . p > c for all three.

    `tol` moves every edge inward (tol > 0, as geometry.keepout) or outward (tol < 0).
    """
    p = np.asarray(keepouts, dtype=float).reshape(-1, 3, 2)
    a, b = p, np.roll(p, -1, axis=1)
    d = b - a
    area2 = (p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1]) - (p[:, 2, 0] - p[:, 0, 0]) * (
        p[:, 1, 1] - p[:, 0, 1]
    )
    sign = np.where(area2 > 0, 1.0, -1.0)[:, None, None]
    nrm = sign * np.stack([-d[..., 1], d[..., 0]], axis=-1) / np.hypot(d[..., 0], d[..., 1])[..., None]
    c = (nrm * a).sum(-1) + tol
    return nrm, c


def segments_hit(x0, y0, x1, y1, nrm: np.ndarray, off: np.ndarray) -> np.ndarray:
    """Vectorised Cyrus-Beck: does each segment meet the interior of any (moved) triangle?"""
    x0, y0, x1, y1 = (np.asarray(v, dtype=float).ravel() for v in (x0, y0, x1, y1))
    s = x0.size
    hit = np.zeros(s, dtype=bool)
    if s == 0 or nrm.shape[0] == 0:
        return hit
    dx, dy = x1 - x0, y1 - y0
    bx0, bx1 = np.minimum(x0, x1), np.maximum(x0, x1)
    by0, by1 = np.minimum(y0, y1), np.maximum(y0, y1)
    with np.errstate(divide="ignore", invalid="ignore"):
        for t in range(nrm.shape[0]):
            # Vertices of the moved triangle bound it; skip segments whose boxes miss it.
            verts = _moved_vertices(nrm[t], off[t])
            m = ~((bx1 < verts[:, 0].min()) | (bx0 > verts[:, 0].max())
                  | (by1 < verts[:, 1].min()) | (by0 > verts[:, 1].max()))  # fmt: skip
            m &= ~hit
            if not m.any():
                continue
            sel = np.flatnonzero(m)
            n_ = nrm[t]  # (3, 2)
            num = off[t][None, :] - (x0[sel, None] * n_[None, :, 0] + y0[sel, None] * n_[None, :, 1])
            den = dx[sel, None] * n_[None, :, 0] + dy[sel, None] * n_[None, :, 1]
            ratio = num / den
            lo = np.max(np.where(den > 0, ratio, -np.inf), axis=1, initial=0.0)
            hi = np.min(np.where(den < 0, ratio, np.inf), axis=1, initial=1.0)
            parallel_out = np.any((den == 0) & (num >= 0), axis=1)
            hit[sel] = (lo < hi) & ~parallel_out
    return hit


def _moved_vertices(nrm: np.ndarray, off: np.ndarray) -> np.ndarray:
    out = np.empty((3, 2))
    for i in range(3):
        a1, b1 = nrm[i]
        a2, b2 = nrm[(i + 1) % 3]
        c1, c2 = off[i], off[(i + 1) % 3]
        det = a1 * b2 - a2 * b1
        out[i] = ((c1 * b2 - c2 * b1) / det, (a1 * c2 - a2 * c1) / det)
    return out


def line_integrals(field_: Field, x0, y0, x1, y1) -> np.ndarray:
    """Cost integrals along many straight segments at once: the field's exact closed form
    (`Field.line_integrals`), bounded work per segment whatever the sigmas."""
    return field_.line_integrals(x0, y0, x1, y1)


def _visibility(instance: Instance, px: np.ndarray, py: np.ndarray, eps: float):
    """Euclidean shortest paths around the keep-outs (visibility graph).

    Vertices: the nodes and every keep-out corner pushed out along its bisector so that it is
    2*eps from both of its edges (dropped when outside the map). Two vertices see each other
    when the segment between them misses every triangle grown by eps; growing catches a path
    along the shared edge of two triangles that compose one region. Returns distances
    (W, M) from each waypoint centre, predecessors (W, M) and the vertex coordinates.
    """
    tris = np.asarray(instance.keepouts, dtype=float).reshape(-1, 3, 2)
    corners = []
    for tri in tris:
        for i in range(3):
            a, b, c = tri[i], tri[(i + 1) % 3], tri[(i + 2) % 3]
            u = (b - a) / np.hypot(*(b - a)) + (c - a) / np.hypot(*(c - a))
            nu = np.hypot(*u)
            if nu < 1e-12:
                continue
            u = -u / nu  # outward bisector
            e1 = (b - a) / np.hypot(*(b - a))
            sin_half = abs(float(e1[0] * u[1] - e1[1] * u[0]))
            if sin_half < 1e-9:
                continue
            q = a + u * (2.0 * eps / sin_half)
            if 0.0 <= q[0] <= instance.size[0] and 0.0 <= q[1] <= instance.size[1]:
                corners.append(q)
    cx = np.array([q[0] for q in corners])
    cy = np.array([q[1] for q in corners])
    vx, vy = np.concatenate([px, cx]), np.concatenate([py, cy])
    m = vx.size
    nrm, off = halfplanes(instance.keepouts, -eps)
    ii, jj = np.triu_indices(m, k=1)
    hit = segments_hit(vx[ii], vy[ii], vx[jj], vy[jj], nrm, off)
    d = np.hypot(vx[ii] - vx[jj], vy[ii] - vy[jj])
    ok = ~hit & (d > 0)
    g = np.full((m, m), np.inf)
    g[ii[ok], jj[ok]] = d[ok]
    g[jj[ok], ii[ok]] = d[ok]
    n_v = len(instance.vehicles)
    dist, pred = graph_search(g, np.arange(n_v, n_v + len(instance.waypoints)))
    return dist, pred, vx, vy


def geometric_paths(instance: Instance, px: np.ndarray, py: np.ndarray) -> tuple[np.ndarray, ...]:
    """Geometric fastest path from every node to every waypoint, ignoring the grid.

    Where the straight segment from the node towards the centre, up to the circle, misses
    every keep-out: that segment; elsewhere the Euclidean shortest path around the keep-outs
    (`_visibility`), shortened by the radius. Returns (K, W) lengths and exact cost integrals
    (nan where there is no such path) and the (K, W) euclid / octile ratio of the straight move.
    """
    n_v, n_w = len(instance.vehicles), len(instance.waypoints)
    k = px.size
    field_ = Field(instance.cost)
    wx, wy = px[n_v:], py[n_v:]
    rad = np.array([w.radius for w in instance.waypoints], dtype=float)

    ex = wx[None, :] - px[:, None]  # (K, W)
    ey = wy[None, :] - py[:, None]
    euclid = np.hypot(ex, ey)
    geo_len = np.maximum(0.0, euclid - rad[None, :])
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = np.where(euclid > 0, geo_len / euclid, 0.0)
    tx, ty = px[:, None] + ex * frac, py[:, None] + ey * frac  # where the circle is met
    pxk = np.broadcast_to(px[:, None], (k, n_w))
    pyk = np.broadcast_to(py[:, None], (k, n_w))
    eps = 1e-7 * max(instance.size)
    if instance.keepouts:
        nrm, off = halfplanes(instance.keepouts, -eps)
        clear = ~segments_hit(pxk, pyk, tx, ty, nrm, off).reshape(k, n_w)
    else:
        clear = np.ones((k, n_w), dtype=bool)
    clear |= geo_len <= 0.0
    geo_int = np.full((k, n_w), np.nan)
    sel = clear
    geo_int[sel] = line_integrals(field_, pxk[sel], pyk[sel], tx[sel], ty[sel])
    geo_len = np.where(clear, geo_len, np.nan)

    todo = np.argwhere(~clear)
    if todo.size:
        dist, pred, vx, vy = _visibility(instance, px, py, eps)
        segs: list[tuple[float, float, float, float, int]] = []
        for pair, (kn, j) in enumerate(todo):
            total = dist[j, kn]
            if not np.isfinite(total):
                continue
            left = max(0.0, float(total) - rad[j])
            geo_len[kn, j] = left
            cur = int(kn)
            while left > 0.0 and cur != n_v + j:
                nxt = int(pred[j, cur])
                seg_len = math.hypot(vx[nxt] - vx[cur], vy[nxt] - vy[cur])
                use = min(seg_len, left) / seg_len
                segs.append((vx[cur], vy[cur], vx[cur] + (vx[nxt] - vx[cur]) * use,
                             vy[cur] + (vy[nxt] - vy[cur]) * use, pair))  # fmt: skip
                left -= seg_len
                cur = nxt
            geo_int[kn, j] = 0.0
        if segs:
            a = np.array(segs)
            vals = line_integrals(field_, a[:, 0], a[:, 1], a[:, 2], a[:, 3])
            per_pair = np.bincount(a[:, 4].astype(np.int64), weights=vals, minlength=len(todo))
            geo_int[todo[:, 0], todo[:, 1]] += per_pair

    with np.errstate(divide="ignore", invalid="ignore"):
        octile = np.maximum(np.abs(ex), np.abs(ey)) + (SQRT2 - 1.0) * np.minimum(np.abs(ex), np.abs(ey))
        ratio = np.where(octile > 0, euclid / octile, 1.0)
    return geo_len, geo_int, ratio


def correct(
    grid: Grid,
    geo_len: np.ndarray,
    geo_int: np.ndarray,
    ratio: np.ndarray,
    g_flen: np.ndarray,
    g_fint: np.ndarray,
    g_clen: np.ndarray,
    g_cint: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Line-of-sight correction of the grid estimates (arrays (K, W), K = V + W nodes).

    - Where the straight segment from the node to the waypoint's centre, shortened by the
      radius, misses every keep-out: fast_len = max(0, euclid - radius) and fast_int = the
      exact line integral along that segment.
    - Elsewhere: the Euclidean shortest path around the keep-outs (visibility graph, see
      `_visibility`), shortened by the radius, with the exact integral along its polyline.
    - Gaps the grid does not let through: the router flies the grid, so where the grid's best
      (its length divided by the worst octile factor 1.0824, less two cells for the endpoints)
      exceeds the geometric length by more than 25% plus four cells, that grid bound is used
      instead, with the grid fastest path's integral scaled alike. Smaller differences are the
      grid's margins around keep-outs (it blocks every touched cell), which are not flown.
    - No geometric path (a node inside a grown keep-out): the grid path scaled by the
      euclid / octile ratio of the straight move.
    - The cheapest path keeps the grid's cost/length shape but is divided by the same pair's
      grid overestimate kappa = grid_fast_len / fast_len, clipped to [1/1.0824, 1.0824].
    - Consistency: where the corrected fast path is at least as cheap as the cheapest, the
      cheapest becomes the fast path; where the cheapest is cheaper but no slower (within
      0.1%), the fast path takes its cost and both become one point (slope 0).
    Pairs the grid cannot reach at all stay inf.
    """
    reach = np.isfinite(g_flen) & np.isfinite(g_cint)
    # What the grid lets through at best: its length deflated by the worst octile factor,
    # less two cells for the endpoints.
    floor = np.maximum(0.0, g_flen - 2.0 * grid.cell) / OCTILE_MAX
    have_geo = np.isfinite(geo_len)
    # A gap the grid does not let through: the grid's best is far (25% + 4 cells) longer than
    # the geometric path. Smaller differences are the grid's margins around keep-outs (it
    # blocks every touched cell), which a smoothed route does not need, so geometry stands.
    gap = have_geo & (floor > 1.25 * geo_len + 4.0 * grid.cell)
    use_geo = have_geo & ~gap
    with np.errstate(divide="ignore", invalid="ignore"):
        # Without a geometric path: the grid path scaled by euclid/octile of the straight move.
        scaled = np.where(have_geo, floor, g_flen * ratio)
        fast_len = np.where(use_geo, geo_len, scaled)
        grid_scale = np.where(g_flen > 0, fast_len / g_flen, 0.0)
        fast_int = np.where(use_geo, geo_int, g_fint * grid_scale)
        kappa = np.clip(np.where(fast_len > 0, g_flen / fast_len, 1.0), 1.0 / OCTILE_MAX, OCTILE_MAX)
    cheap_len = g_clen / kappa
    cheap_int = g_cint / kappa

    fast_is_cheaper = ~(cheap_int < fast_int)
    cheap_len = np.where(fast_is_cheaper, fast_len, cheap_len)
    cheap_int = np.where(fast_is_cheaper, fast_int, cheap_int)
    # A cheaper path that is no slower (within 0.1%) is the fast path: one point, no slope
    # (a near-zero span would make an absurd improvement slope).
    same_time = cheap_len <= fast_len * (1.0 + 1e-3) + 1e-6 * grid.cell
    fast_int = np.where(same_time, np.minimum(fast_int, cheap_int), fast_int)
    cheap_len = np.where(same_time, fast_len, cheap_len)
    cheap_int = np.where(same_time, fast_int, cheap_int)
    out = []
    for a in (fast_len, fast_int, cheap_len, cheap_int):
        out.append(np.where(reach, a, np.inf).astype(float))
    return out[0], out[1], out[2], out[3]
