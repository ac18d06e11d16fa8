"""TSPLIB EUC_2D files as WAMP instances: the paper's TSP reduction ("Relations to Other Problems").

One vehicle with a tiny turn radius (1e-3 x the map's larger side), speed 1 and a uniform cost
rate 1, so cost = distance flown. It starts at the file's first city heading towards the nearest
other city; every other city is a waypoint of radius 0 (id `c<node>`, node numbers as in the
file, so `.opt.tour` files map directly), and a final waypoint `return` sits on the first city and
is forced last by relative constraints (every other waypoint -> `return`, min 0). A complete
plan is therefore a closed tour. No windows.

Coordinates are shifted so that every city lies at least a margin (2 % of the larger span,
rounded up to a whole number, at least 1) inside the map [0, x_max] x [0, y_max]; the shift is
recorded in the instance `name`. A shift does not change any tour length. TSPLIB's published
optima round every edge to an integer (nint); the WAMP cost is the real Euclidean length (plus the turns), so compare against
the optimal tour's Euclidean length (`tour_length`).
"""

from __future__ import annotations

import math
from pathlib import Path

from ..errors import InputError
from ..model import CostField, Instance, Relative, Vehicle, Waypoint

SUPPORTED = ("EUC_2D",)


def read_tsplib(path: str | Path) -> tuple[str, dict[int, tuple[float, float]], dict[str, str]]:
    """(name, {node: (x, y)} in file order, header) of a TSPLIB file with NODE_COORD_SECTION."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror or exc})") from None
    header: dict[str, str] = {}
    coords: dict[int, tuple[float, float]] = {}
    in_coords = False
    for lineno, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        if not line:
            continue
        if line == "EOF":
            break
        if in_coords:
            parts = line.split()
            if len(parts) != 3:
                if parts[0].isalpha() or parts[0].endswith("_SECTION"):
                    in_coords = False  # another section follows
                    continue
                raise InputError(f"{path}: line {lineno}: expected 'node x y', got {line!r}")
            try:
                node, x, y = int(parts[0]), float(parts[1]), float(parts[2])
            except ValueError:
                raise InputError(f"{path}: line {lineno}: expected 'node x y', got {line!r}") from None
            if not (math.isfinite(x) and math.isfinite(y)):
                raise InputError(f"{path}: line {lineno}: coordinates must be finite")
            if node in coords:
                raise InputError(f"{path}: line {lineno}: node {node} repeats")
            coords[node] = (x, y)
            continue
        if line.startswith("NODE_COORD_SECTION"):
            in_coords = True
            continue
        if ":" in line:
            key, _, value = line.partition(":")
            header[key.strip().upper()] = value.strip()
    name = header.get("NAME", path.stem)
    kind = header.get("EDGE_WEIGHT_TYPE", "")
    if kind not in SUPPORTED:
        raise InputError(
            f"{path}: EDGE_WEIGHT_TYPE {kind or '(missing)'} is not supported; need EUC_2D"
        )
    if len(coords) < 2:
        raise InputError(f"{path}: needs at least 2 cities in NODE_COORD_SECTION, found {len(coords)}")
    if "DIMENSION" in header:
        try:
            dim = int(header["DIMENSION"])
        except ValueError:
            dim = -1
        if dim != len(coords):
            raise InputError(f"{path}: DIMENSION {header['DIMENSION']} but {len(coords)} cities")
    return name, coords, header


def tsp(path: str | Path, *, turn_radius: float | None = None) -> Instance:
    """The WAMP instance of a TSPLIB EUC_2D file (see the module doc)."""
    name, coords, _ = read_tsplib(path)
    nodes = list(coords)
    xs = [p[0] for p in coords.values()]
    ys = [p[1] for p in coords.values()]
    span = max(max(xs) - min(xs), max(ys) - min(ys), 1e-9)
    margin = float(max(1, math.ceil(0.02 * span)))
    dx, dy = margin - min(xs), margin - min(ys)
    size = (_tidy(max(xs) + dx + margin), _tidy(max(ys) + dy + margin))
    pts = {n: (_tidy(x + dx), _tidy(y + dy)) for n, (x, y) in coords.items()}
    first = nodes[0]
    fx, fy = pts[first]
    others = [n for n in nodes[1:] if pts[n] != pts[first]]
    near = min(others or nodes[1:], key=lambda n: math.hypot(pts[n][0] - fx, pts[n][1] - fy))
    heading = math.degrees(math.atan2(pts[near][1] - fy, pts[near][0] - fx)) % 360.0
    r = turn_radius if turn_radius is not None else _tidy(1e-3 * max(size))
    wps = [Waypoint(id=f"c{n}", center=pts[n], radius=0.0) for n in nodes[1:]]
    wps.append(Waypoint(id="return", center=(fx, fy), radius=0.0))
    rels = [Relative(from_=f"c{n}", to="return", min=0.0) for n in nodes[1:]]
    return Instance(
        name=f"{name} (TSPLIB EUC_2D, start c{first}; coordinates shifted by [{dx:g}, {dy:g}])",
        size=size,
        vehicles=(Vehicle(id="v1", start=(fx, fy), heading=heading, speed=1.0, turn_radius=r),),
        waypoints=tuple(wps),
        relative=tuple(rels),
        cost=CostField(base=1.0),
    )


def _tidy(v: float) -> float:
    """Drop the binary noise of the shift (12 significant digits)."""
    return float(f"{v:.12g}")


def read_tour(path: str | Path) -> list[int]:
    """The node sequence of a TSPLIB .tour file (TOUR_SECTION, ended by -1 or EOF)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror or exc})") from None
    tour: list[int] = []
    inside = False
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("TOUR_SECTION"):
            inside = True
            continue
        if not inside or not line:
            continue
        if line in ("-1", "EOF"):
            break
        tour.extend(int(t) for t in line.split() if t != "-1")
    return tour


def tour_length(coords: dict[int, tuple[float, float]], tour: list[int], *,
                rounded: bool = False) -> float:
    """Closed-tour length; `rounded` uses TSPLIB's nint convention for each edge."""
    total = 0.0
    for a, b in zip(tour, tour[1:] + tour[:1], strict=True):
        d = math.hypot(coords[a][0] - coords[b][0], coords[a][1] - coords[b][1])
        total += math.floor(d + 0.5) if rounded else d
    return total


def read_optima(csv_path: str | Path) -> dict[str, float]:
    """name -> optimal tour length from an `optima.csv` (name,optimal_tour_length)."""
    out: dict[str, float] = {}
    for line in Path(csv_path).read_text(encoding="utf-8").splitlines()[1:]:
        if line.strip():
            name, value = line.split(",")[:2]
            out[name.strip()] = float(value)
    return out
