"""The router: one vehicle at a time, one leg at a time (paper, "Routing").

Each leg runs the paper's three phases: a grid path (time-constrained A*), smoothing with Dubins
connections at both ends, and extension to the scheduled time. When a leg cannot be flown in
time, a `RouteFailure` carries its honest minimum duration back to the timetable (paper, "When
Routing Fails"); see `route_vehicle` for the order in which alternatives are tried.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from ..geometry.segments import Pose, Seg
from ..model import Instance
from ..stages import Estimates, RouteFailure
from .cache import CachedLeg, LegCache
from .extension import TWO_PI
from .legs import FailedLeg, FlownLeg, LegRouter
from .params import RouterParams
from .pieces import Piece, end_pose, rechain

# The reason of a route ended by `should_stop` (out of time, or interrupted) before a leg.
STOPPED = "routing stopped before this leg"


@dataclass(frozen=True)
class VehicleRoute:
    """A vehicle's flown path; visit k happens at visit_times[k] (arc length speed x time).

    legs_routed: legs of the route (all of them, cache hits included); cache_hits: those re-used.
    """

    segs: tuple[Seg, ...]
    visit_times: tuple[float, ...]
    legs_routed: int
    cache_hits: int



def cached_legs(instance: Instance, v: int, route: Sequence[int], times: Sequence[float],
                cache: LegCache) -> int:
    """How many legs of the route, from its start, the cache already holds as flown (a
    measure of the work `route_vehicle` has left; nothing is counted as a hit)."""
    veh = instance.vehicles[v]
    pose = Pose(float(veh.start[0]), float(veh.start[1]), math.radians(veh.heading))
    t_prev = 0.0
    for k, (j, t) in enumerate(zip(route, times, strict=True)):
        leg = cache.peek(cache.key(v, pose, int(j), t_prev, float(t)))
        if leg is None or leg.pieces is None:
            return k
        pose = end_pose(pose, rechain(pose, list(leg.pieces)))
        t_prev = float(t)
    return len(route)


def route_vehicle(
    instance: Instance,
    estimates: Estimates,
    v: int,
    route: Sequence[int],
    times: Sequence[float],
    *,
    params: RouterParams = RouterParams(),
    cache: LegCache | None = None,
    next_hint: bool = True,
    should_stop: Callable[[], bool] | None = None,
) -> VehicleRoute | RouteFailure:
    """Fly vehicle v through waypoints `route`, reaching route[k] exactly at times[k].

    Per leg (from the previous leg's end pose, or the vehicle's start):
    1. A* on the grid, pruned by the leg's length budget speed x duration, smoothed and joined
       with Dubins curves; the best clear candidate that fits is stretched to the exact length.
       If smoothing made the leg late, A* is re-run with a budget tightened by the overshoot.
    2. Otherwise the fastest grid path (dist_to downhill) and direct Dubins curves are tried.
    3. Otherwise a `RouteFailure` is returned with the smallest duration above the scheduled
       one at which a found candidate flies (its own length, or its length plus a loop when it
       arrived early and could not be stretched), re-routed once to make sure it is honest.
    next_hint: score the heading at each waypoint with the next leg's egress too.
    should_stop: asked before each leg; when it says so, the route ends there as a failure of
    that leg with reason `STOPPED`, no minimum duration (nan), and the legs flown before it as
    its `late_segs` and `late_times`.
    """
    if len(route) != len(times):
        raise ValueError(f"route has {len(route)} waypoints but times has {len(times)}")
    router = LegRouter(instance, estimates, v, params)
    times_f = [float(t) for t in times]
    n = len(route)
    V = len(instance.vehicles)
    # Per routed leg: (start pose, length flown before it, its pieces, its segments).
    legs: list[tuple[Pose, float, list[Piece], list[Seg]]] = []
    hits = 0
    repairs = params.repairs

    def state(k: int) -> tuple[Pose, float, float]:
        if k == 0:
            return router.start, 0.0, 0.0
        pose, cum, _pieces, segs = legs[k - 1]
        return end_pose(pose, segs), cum + sum(sg.length for sg in segs), times_f[k - 1]

    def next_of(k: int) -> tuple[int | None, float]:
        if not (next_hint and k + 1 < n):
            return None, math.inf
        return int(route[k + 1]), router.speed * (times_f[k + 1] - times_f[k])

    def fly(k: int, next_cut: float = 0.0, use_cache: bool = True,
            verify: bool = True) -> FlownLeg | FailedLeg:
        nonlocal hits
        pose, cum, t_prev = state(k)
        j = int(route[k])
        nxt, next_need = next_of(k)
        need = router.speed * times_f[k] - cum
        key = cache.key(v, pose, j, t_prev, times_f[k]) if cache is not None else None
        if use_cache and cache is not None:
            cached = cache.get(key)
            if cached is not None:
                hits += 1
                if cached.pieces is None:
                    return FailedLeg(cached.min_length, cached.reason)
                return FlownLeg(list(cached.pieces))
        res = None
        if use_cache and cache is not None and nxt is not None:
            # Arriving where the rest of the route's legs start, as they are held flown.
            target = cache.arrival(v, j, nxt, times_f[k], times_f[k + 1])
            if target is not None and router.goal(j).achieved_by(target, 0.0):
                res = router.leg_to(pose, need, j, target)
        if res is None:
            res = router.leg(pose, need, j, nxt, next_need - next_cut, verify=verify)
        if cache is not None and use_cache:
            cache.put(key, CachedLeg(tuple(res.pieces)) if isinstance(res, FlownLeg)
                      else CachedLeg(None, res.min_length, res.reason))
        return res

    def keep(k: int, res: FlownLeg) -> None:
        pose, cum, _t = state(k)
        segs = rechain(pose, res.pieces)
        del legs[k:]
        legs.append((pose, cum, res.pieces, segs))

    fails: list[RouteFailure] = []
    k = 0
    while k < n:
        if should_stop is not None and should_stop():
            if fails:
                break  # the look-ahead stops too: the failures found so far go back
            node = v if k == 0 else V + int(route[k - 1])
            return RouteFailure(vehicle=v, leg=k, node=node, waypoint=int(route[k]), min_duration=math.nan,
                                reason=STOPPED, late_segs=tuple(sg for leg in legs for sg in leg[3]),
                                late_times=tuple(times_f[:k]), legs_routed=len(legs))  # fmt: skip
        # After a failure the rest is look-ahead, flown on shifted times that the next
        # timetable will change anyway: its failures are reported unverified.
        res = fly(k, verify=not fails)
        if isinstance(res, FlownLeg):
            keep(k, res)
            k += 1
            continue
        # Late leg: re-route the leg before it so that it arrives further on (paper, "When Routing
        # Fails", done locally first), a few times; otherwise report the original failure.
        first = res
        _pose, cum_k, _t = state(k)
        deficit = res.min_length - (router.speed * times_f[k] - cum_k)
        # Moving the arrival inside the previous waypoint's circle (and turning less) can win
        # back about its diameter plus a loop; larger deficits go back to the timetable.
        reach = (2.0 * float(instance.waypoints[int(route[k - 1])].radius) + TWO_PI * router.r
                 if k > 0 else 0.0)
        if k > 0 and repairs > 0 and math.isfinite(res.min_length) and deficit <= reach:
            saved = list(legs)
            cut = 0.0
            fixed = False
            for _attempt in range(repairs):
                if not deficit > 0.0:
                    break
                cut += deficit + 0.05 * router.r
                prev = fly(k - 1, next_cut=cut, use_cache=False, verify=False)
                if not isinstance(prev, FlownLeg) or prev.pieces == legs[k - 1][2]:
                    break  # the previous leg cannot (or does not) arrive any differently
                keep(k - 1, prev)
                again = fly(k, use_cache=False, verify=False)
                if isinstance(again, FlownLeg):
                    keep(k, again)
                    fixed = True
                    break
                _pose, cum_k, _t = state(k)
                new_deficit = again.min_length - (router.speed * times_f[k] - cum_k)
                if not new_deficit < deficit:
                    break
                deficit = new_deficit
            if fixed:
                if cache is not None:
                    for i in (k - 1, k):
                        pose_i, _c, pieces_i, _s = legs[i]
                        _p, _cc, t_prev_i = state(i)
                        cache.put(cache.key(v, pose_i, int(route[i]), t_prev_i, times_f[i]),
                                  CachedLeg(tuple(pieces_i)))
                k += 1
                continue
            legs[:] = saved
        node = v if k == 0 else V + int(route[k - 1])
        fails.append(RouteFailure(
            vehicle=v, leg=k, node=node, waypoint=int(route[k]),
            min_duration=first.min_length / router.speed, reason=first.reason,
        ))
        # Look ahead: fly this leg at its minimum and go on, everything after it that much later.
        if len(fails) > params.lookahead or not math.isfinite(first.min_length):
            break
        pose, cum_k, _t = state(k)
        shift = (first.min_length - (router.speed * times_f[k] - cum_k)) / router.speed
        if not shift > 0.0:
            break
        for i in range(k, n):
            times_f[i] += shift
        if first.flown is not None:
            late = FlownLeg(first.flown)
        else:
            nxt, next_need = next_of(k)
            late = router.leg(pose, first.min_length, int(route[k]), nxt, next_need, verify=False)
            if not isinstance(late, FlownLeg):
                break
        if cache is not None:
            # The next timetable most likely gives this leg exactly the reported minimum: then
            # this leg, and the look-ahead legs flown after it, are found in the cache.
            t_prev = state(k)[2]
            cache.put(cache.key(v, pose, int(route[k]), t_prev, t_prev + first.min_length / router.speed),
                      CachedLeg(tuple(late.pieces)))
        keep(k, late)
        k += 1
    segs_all = tuple(sg for leg in legs for sg in leg[3])
    if fails:
        whole = len(legs) == n  # the look-ahead flew every leg
        return replace(fails[0], later=tuple(fails[1:]), late_segs=segs_all if whole else (),
                       late_times=tuple(times_f) if whole else (), legs_routed=len(legs))  # fmt: skip
    return VehicleRoute(segs_all, tuple(times_f), n, hits)
