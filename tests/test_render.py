"""Pictures of instances and plans: files of the right kind, text that names the waypoints."""

from __future__ import annotations

import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from wamp_cli.errors import UsageError
from wamp_cli.geometry.segments import Pose, chain, to_model
from wamp_cli.model import PLAN_FORMAT, Instance, Plan, Unassigned, VehiclePlan, Visit
from wamp_cli.render import render
from wamp_cli.render.constraints import WINDOW_LABELS
from wamp_cli.render.style import PALETTE

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
ROOT = Path(__file__).resolve().parent.parent
EXAMPLE_PLAN = ROOT / "instances" / "example.plan.json"


def small_instance(**changes) -> Instance:
    data = {
        "name": "render-test",
        "size": [100, 80],
        "units": {"distance": "mi", "time": "h"},
        "vehicles": [
            {"id": "uav1", "start": [10, 10], "heading": 0, "speed": 50, "turn_radius": 5},
            {"id": "uav2", "start": [90, 70], "heading": 225, "speed": 40, "turn_radius": 3},
        ],
        "waypoints": [
            {"id": "alpha", "center": [40, 10], "radius": 2},
            {"id": "bravo", "center": [50, 20], "radius": 0, "heading": [80, 100]},
            {"id": "charlie", "center": [70, 50], "radius": 4, "heading": [350, 10]},
            {"id": "delta", "center": [20, 60], "radius": 1, "heading": [10, 10]},
        ],
        "cost": {
            "base": 1.0,
            "gaussians": [
                {"center": [60, 40], "height": 10, "sigma": [10, 6], "correlation": 0.3},
            ],
        },
        "keepouts": [[[25, 30], [40, 30], [32, 45]]],
    }
    data.update(changes)
    return Instance.model_validate(data)


def small_plan() -> Plan:
    """uav1 flies a line to alpha, then a left quarter circle to bravo; delta is unassigned."""
    inst = small_instance()
    v = inst.vehicles[0]
    segs = chain(Pose(10.0, 10.0, 0.0), [(0, 0.0, 30.0), (1, 10.0, 10.0 * math.pi / 2)])
    t_alpha = 30.0 / v.speed
    t_bravo = (30.0 + 10.0 * math.pi / 2) / v.speed
    end = segs[-1].end()
    uav1 = VehiclePlan(
        id="uav1",
        visits=(
            Visit(waypoint="alpha", time=t_alpha, pose=(40.0, 10.0, 0.0)),
            Visit(waypoint="bravo", time=t_bravo, pose=(end.x, end.y, 90.0)),
        ),
        path=tuple(to_model(s) for s in segs),
        cost=1.234,
        makespan=t_bravo,
    )
    uav2 = VehiclePlan(
        id="uav2",
        visits=(Visit(waypoint="charlie", time=0.5, pose=(70.0, 50.0, 0.0)),),
        path=tuple(to_model(s) for s in chain(Pose(90.0, 70.0, math.radians(225)), [(0, 0, 28.0)])),
        cost=0.7,
        makespan=0.5,
    )
    return Plan(
        format=PLAN_FORMAT,
        instance=inst,
        status="partial",
        objective=1.934,
        cost=1.934,
        makespan=t_bravo,
        unassigned=(Unassigned(waypoint="delta", reason="test"),),
        vehicles=(uav1, uav2),
    )


def svg_texts(path: Path) -> list[str]:
    root = ET.parse(path).getroot()
    return ["".join(el.itertext()) for el in root.iter() if el.tag.endswith("}text")]


@pytest.mark.parametrize("make", [small_instance, small_plan], ids=["instance", "plan"])
def test_png(tmp_path: Path, make) -> None:
    out = tmp_path / "picture.png"
    render(make(), out)
    data = out.read_bytes()
    assert data.startswith(PNG_SIGNATURE)
    assert len(data) > 20_000
    assert [p.name for p in tmp_path.iterdir()] == ["picture.png"]  # no temporary file left


@pytest.mark.parametrize("make", [small_instance, small_plan], ids=["instance", "plan"])
def test_svg_parses_and_names_waypoints(tmp_path: Path, make) -> None:
    out = tmp_path / "picture.SVG"  # the extension is matched without regard to case
    render(make(), out)
    assert out.stat().st_size > 10_000
    texts = svg_texts(out)
    joined = "\n".join(texts)
    for wid in ("alpha", "bravo", "charlie", "delta"):
        assert wid in joined
    assert "uav1" in joined and "uav2" in joined
    assert "cost rate" in joined


def test_plan_labels_and_title(tmp_path: Path) -> None:
    out = tmp_path / "plan.svg"
    render(small_plan(), out)
    texts = svg_texts(out)
    joined = "\n".join(texts)
    assert "alpha @ 0.6" in joined  # 30 mi at 50 mph, formatted compactly
    assert "bravo @ 0.914" in joined
    assert "partial" in joined and "objective 1.93" in joined
    assert any("unassigned (1): delta" in t for t in texts)


def test_title_override(tmp_path: Path) -> None:
    out = tmp_path / "plan.svg"
    render(small_plan(), out, title="My fleet")
    joined = "\n".join(svg_texts(out))
    assert "My fleet" in joined
    assert "render-test" not in joined
    assert "makespan" in joined  # the statistics line stays


@pytest.mark.parametrize("name", ["out.pdf", "out", "out.png.txt", "out.jpeg"])
def test_bad_extension(tmp_path: Path, name: str) -> None:
    out = tmp_path / name
    with pytest.raises(UsageError, match=r"\.png, \.svg") as info:
        render(small_instance(), out)
    message = str(info.value)
    assert "\n" not in message
    assert (Path(name).suffix or "none") in message
    assert not out.exists()


def test_empty_instance(tmp_path: Path) -> None:
    inst = Instance.model_validate(
        {
            "size": [50, 200],
            "vehicles": [{"id": "v", "start": [0, 0], "heading": 90, "speed": 1, "turn_radius": 1}],
            "cost": {"base": 2.5},
        }
    )
    for ext in ("png", "svg"):
        out = tmp_path / f"empty.{ext}"
        render(inst, out)
        assert out.stat().st_size > 5_000
    ET.parse(tmp_path / "empty.svg")


def test_plan_with_idle_vehicle_and_no_visits(tmp_path: Path) -> None:
    inst = small_instance(waypoints=[], keepouts=[])
    plan = Plan(
        format=PLAN_FORMAT,
        instance=inst,
        status="complete",
        objective=0.0,
        cost=0.0,
        makespan=0.0,
        unassigned=(),
        vehicles=tuple(VehiclePlan(id=v.id, visits=(), path=(), cost=0.0, makespan=0.0) for v in inst.vehicles),
    )
    out = tmp_path / "idle.png"
    render(plan, out)
    assert out.read_bytes().startswith(PNG_SIGNATURE)


def test_replaces_existing_file(tmp_path: Path) -> None:
    out = tmp_path / "pic.png"
    out.write_bytes(b"old")
    os.chmod(out, 0o640)
    render(small_instance(), out)
    assert out.read_bytes().startswith(PNG_SIGNATURE)
    assert out.stat().st_mode & 0o777 == 0o640


def test_creates_missing_folder(tmp_path: Path) -> None:
    out = tmp_path / "deep" / "er" / "pic.svg"
    render(small_instance(), str(out))
    ET.parse(out)


def test_same_picture_twice(tmp_path: Path) -> None:
    for ext in ("png", "svg"):
        render(small_plan(), tmp_path / f"a.{ext}")
        render(small_plan(), tmp_path / f"b.{ext}")
        assert (tmp_path / f"a.{ext}").read_bytes() == (tmp_path / f"b.{ext}").read_bytes()


# ----------------------------------------------------------------------------- constraints, timeline


def constrained_instance(**changes) -> Instance:
    """The small instance with a window, a pin, a forbidden vehicle and two relative constraints."""
    data = small_instance().model_dump(mode="json", by_alias=True)
    wps = data["waypoints"]
    wps[0].update(window=[0.5, 2.0], vehicle="uav2")
    wps[1].update(forbidden_vehicles=["uav1"])
    wps[2].update(window=[1.0, None])
    data["relative"] = [{"from": "alpha", "to": "charlie", "min": 0.5, "max": 1.0},
                        {"from": "charlie", "to": "delta", "max": 2.0}]  # fmt: skip
    data.update(changes)
    return Instance.model_validate(data)


def test_instance_constraints_are_labelled(tmp_path: Path) -> None:
    out = tmp_path / "constraints.svg"
    render(constrained_instance(), out)
    texts = svg_texts(out)
    assert "[0.5, 2] · only uav2" in texts  # alpha: window and pin
    assert "not uav1" in texts  # bravo
    assert "[1, open]" in texts  # charlie's window without an end
    assert "Δt [0.5, 1]" in texts and "Δt ≤ 2" in texts
    assert not any(t.startswith("[0, open]") for t in texts)  # delta's default window says nothing
    legend = "\n".join(texts)
    assert "pinned (its vehicle's colour)" in legend and "relative timing (from → to)" in legend


def test_a_pin_is_drawn_in_its_vehicles_colour(tmp_path: Path) -> None:
    pinned, plain = tmp_path / "pinned.svg", tmp_path / "plain.svg"
    render(constrained_instance(), pinned)
    render(small_instance(), plain)
    uav2 = PALETTE[1].lower()
    assert uav2 in pinned.read_text().lower()  # the ring and uav2's start, coloured for the pin
    assert uav2 not in plain.read_text().lower()  # without pins an instance's starts are black


def test_a_crowded_map_labels_no_windows_but_still_vehicles(tmp_path: Path) -> None:
    many = [{"id": f"w{i}", "center": [5 + 4 * (i % 20), 5 + 30 * (i // 20)], "radius": 1,
             "window": [0.1, 3.0], **({"forbidden_vehicles": ["uav1"]} if i == 0 else {})}
            for i in range(WINDOW_LABELS + 1)]  # fmt: skip
    out = tmp_path / "crowded.svg"
    render(small_instance(waypoints=many, keepouts=[]), out)
    texts = svg_texts(out)
    assert not any("[0.1, 3]" in t for t in texts)
    assert "not uav1" in texts


def test_a_plan_has_a_timeline_row_per_vehicle(tmp_path: Path) -> None:
    inst = constrained_instance()
    plan = small_plan().model_copy(update={"instance": inst})
    out = tmp_path / "timeline.svg"
    render(plan, out)
    texts = svg_texts(out)
    assert any(t.startswith("visits (dots) in their windows (bars)") for t in texts)
    assert "time (h)" in texts
    # The y labels of the timeline: the vehicles, then the unassigned waypoints' row.
    assert texts.count("uav1") == 2 and texts.count("uav2") == 2 and "unassigned" in texts
    assert texts.count("delta") >= 2  # on the map, and on the unassigned row of the timeline


def test_an_instance_has_no_timeline(tmp_path: Path) -> None:
    out = tmp_path / "instance.svg"
    render(constrained_instance(), out)
    assert not any("visits (dots)" in t for t in svg_texts(out))


def test_standard_output_takes_a_format(tmp_path: Path, capfdbinary) -> None:
    render(small_instance(), "-")
    assert capfdbinary.readouterr().out.startswith(PNG_SIGNATURE)
    render(small_instance(), "-", fmt="svg")
    svg = capfdbinary.readouterr().out
    assert ET.fromstring(svg).tag.endswith("svg")
    with pytest.raises(UsageError, match="contradicts"):
        render(small_instance(), tmp_path / "x.png", fmt="svg")
    with pytest.raises(UsageError, match="png, svg"):
        render(small_instance(), "-", fmt="gif")


def wamp(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "wamp_cli", *args], capture_output=True, cwd=ROOT, timeout=120)


def test_cli_writes_the_picture_to_standard_output(tmp_path: Path) -> None:
    png = wamp("render", str(EXAMPLE_PLAN), "-o", "-")
    assert png.returncode == 0, png.stderr
    assert png.stdout.startswith(PNG_SIGNATURE) and png.stderr == b""
    svg = wamp("render", str(EXAMPLE_PLAN), "-o", "-", "--format", "svg")
    assert svg.returncode == 0 and ET.fromstring(svg.stdout).tag.endswith("svg")
    wrong = wamp("render", str(EXAMPLE_PLAN), "-o", str(tmp_path / "x.png"), "--format", "svg")
    assert wrong.returncode == 2 and wrong.stdout == b"" and len(wrong.stderr.splitlines()) == 1
    assert not (tmp_path / "x.png").exists()
