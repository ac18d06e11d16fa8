"""Loading instances and plans: the malformed-instance corpus, and the good paths."""

from __future__ import annotations

import io
import json
import re
import sys
import time
from pathlib import Path

import pytest
import yaml

from wamp_cli.errors import InputError, InstanceError, PlanError, UsageError
from wamp_cli.files import (
    MAX_ERRORS_SHOWN,
    MAX_NODES,
    PLAN_FORMATS,
    REPORT_FORMATS,
    instance_from_data,
    instance_to_data,
    load_any,
    load_instance,
    load_plan,
    output_format,
    parse_document,
    plan_from_data,
    plan_to_json,
    plan_to_yaml,
)
from wamp_cli.model import PLAN_FORMAT, Instance, Plan

BAD = Path(__file__).parent / "data" / "bad_instances"
EXAMPLE_PLAN = Path(__file__).resolve().parent.parent / "instances" / "example.plan.json"
EXPECTED: dict[str, str] = yaml.safe_load((BAD / "expected.yaml").read_text(encoding="utf-8"))
BAD_FILES = sorted(p.name for p in BAD.iterdir() if p.name != "expected.yaml")

GOOD_YAML = """\
name: good-2v-3w
size: [200, 150]
units: {distance: mi, time: h}
vehicles:
  - id: uav1
    start: [10, 10]
    heading: 45
    speed: 120
    turn_radius: 1.5
  - id: uav2
    start: [190.5, 0]
    heading: 370
    speed: 100.0
    turn_radius: 2
waypoints:
  - id: w1
    center: [50, 60]
    radius: 2.0
    window: [0, 4.0]
    heading: [350, 10]
    forbidden_vehicles: [uav2]
  - id: w2
    center: [200, 150]
    radius: 0
  - id: w3
    center: [120, 30]
    radius: 1
    window: [1.5, null]
relative:
  - {from: w1, to: w2, min: 0.5, max: 1.0}
  - {from: w3, to: w1, max: 2}
cost:
  base: 1.0
  gaussians:
    - {center: [100, 100], height: 20, sigma: [15, 10], correlation: 0.3}
    - {center: [40, 40], height: 0, sigma: 5}
keepouts:
  - [[80, 80], [120, 80], [100, 120]]
objective:
  makespan_weight: 2.5
"""


def _write(tmp_path: Path, name: str, text: str | bytes) -> Path:
    p = tmp_path / name
    if isinstance(text, bytes):
        p.write_bytes(text)
    else:
        p.write_text(text, encoding="utf-8")
    return p


class _Stdin:
    def __init__(self, data: bytes):
        self.buffer = io.BytesIO(data)


# ----------------------------------------------------------------------------- the corpus


def test_corpus_and_table_agree() -> None:
    assert len(BAD_FILES) >= 40
    assert set(EXPECTED) == set(BAD_FILES)
    assert any(n.endswith(".json") for n in BAD_FILES)
    assert any(n.endswith(".yaml") for n in BAD_FILES)


@pytest.mark.parametrize("name", BAD_FILES)
def test_bad_instance_rejected(name: str) -> None:
    path = BAD / name
    with pytest.raises((InstanceError, InputError), match=EXPECTED[name]) as info:
        load_instance(path)
    msg = str(info.value)
    assert "\n" not in msg and "\r" not in msg
    assert "Traceback" not in msg
    assert msg.startswith(f"{path}: ")


def test_error_line_names_the_file(tmp_path: Path) -> None:
    p = _write(tmp_path, "my-fleet.yaml", GOOD_YAML.replace("speed: 120", "speed: -1"))
    with pytest.raises(InstanceError) as info:
        load_instance(p)
    assert str(info.value) == (f"{p}: vehicles[0].speed: Input should be greater than 0 (got -1)")
    q = _write(tmp_path, "broken.json", '{"size": [1, 2]')
    with pytest.raises(InputError, match=re.escape(str(q)) + ": line 1 column 16"):
        load_instance(q)


def test_yaml_bomb_refused_fast() -> None:
    t0 = time.perf_counter()
    with pytest.raises(InputError, match=f"more than {MAX_NODES} nodes"):
        load_instance(BAD / "yaml_bomb.yaml")
    assert time.perf_counter() - t0 < 1.0


def test_missing_file_and_directory(tmp_path: Path) -> None:
    with pytest.raises(InputError, match=r"nope\.yaml: no such file"):
        load_instance(tmp_path / "nope.yaml")
    with pytest.raises(InputError, match="is a directory"):
        load_instance(tmp_path)


def test_every_error_is_shown() -> None:
    data = yaml.safe_load(GOOD_YAML)
    data["vehicles"][0]["speed"] = 0
    data["vehicles"][1]["turn_radius"] = -2
    with pytest.raises(InstanceError) as info:
        instance_from_data(data, "x")
    assert str(info.value) == (
        "x: vehicles[0].speed: Input should be greater than 0 (got 0); "
        "vehicles[1].turn_radius: Input should be greater than 0 (got -2)"
    )


def test_a_typo_comes_first_and_explains_the_missing_field() -> None:
    data = yaml.safe_load(GOOD_YAML)
    data["vehicles"][0]["speed"] = 0
    data["vehicles"][1]["turn_raduis"] = data["vehicles"][1].pop("turn_radius")
    with pytest.raises(InstanceError) as info:
        instance_from_data(data, "x")
    assert str(info.value) == (
        "x: vehicles[1].turn_raduis: unknown key (value 2); did you mean 'turn_radius'?; "
        "vehicles[0].speed: Input should be greater than 0 (got 0)"
    )  # and not "vehicles[1].turn_radius: required field is missing" as well


def test_very_many_errors_end_with_a_count() -> None:
    data = yaml.safe_load(GOOD_YAML)
    data["waypoints"] = [{"id": f"w{i}", "center": [1, 1], "radius": -1} for i in range(MAX_ERRORS_SHOWN + 5)]
    with pytest.raises(InstanceError) as info:
        instance_from_data(data, "x")
    parts = str(info.value).split("; ")
    assert parts[0] == "x: waypoints[0].radius: Input should be greater than or equal to 0 (got -1)"
    assert len(parts) == MAX_ERRORS_SHOWN + 1 and parts[-1] == "and 5 more errors"
    assert "\n" not in str(info.value)


@pytest.mark.parametrize(("where", "key", "nearest"), [
    (("waypoints", 0), "windw", "window"),
    ((), "keep_outs", "keepouts"),
    ((), "waypionts", "waypoints"),
    (("relative", 0), "frm", "from"),  # the alias, as the file writes it
    (("cost", "gaussians", 0), "corelation", "correlation"),
    (("objective",), "makespan_wieght", "makespan_weight"),
])  # fmt: skip
def test_an_unknown_key_gets_the_nearest_allowed_one(where: tuple, key: str, nearest: str) -> None:
    data = yaml.safe_load(GOOD_YAML)
    data.setdefault("objective", {})
    node = data
    for part in where:
        node = node[part]
    node[key] = node.pop(nearest) if nearest in node else 1
    with pytest.raises(InstanceError) as info:
        instance_from_data(data, "x")
    path = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in (*where, key)).lstrip(".")
    assert re.fullmatch(rf"x: {re.escape(path)}: unknown key \(value .*\); did you mean '{nearest}'\?", str(info.value))


def test_an_unknown_key_with_nothing_near_lists_the_allowed_keys() -> None:
    data = yaml.safe_load(GOOD_YAML)
    data["units"]["mass"] = "kg"
    with pytest.raises(InstanceError, match=r"^x: units\.mass: unknown key \(value 'kg'\); the keys allowed here are distance, time$"):
        instance_from_data(data, "x")


def test_an_unknown_key_in_a_plan_gets_the_nearest_allowed_one() -> None:
    plan = json.loads(EXAMPLE_PLAN.read_text())
    plan["vehicles"][0]["path"][0]["lenght"] = 1.0
    with pytest.raises(PlanError, match=r"^p: vehicles\[0\]\.path\[0\]\.lenght: unknown key \(value 1\.0\); did you mean 'length'\?$"):
        plan_from_data(plan, "p")
    plan = json.loads(EXAMPLE_PLAN.read_text())
    plan["instance"]["waypoints"][1]["windw"] = [0, 1]
    with pytest.raises(PlanError, match=r"^p: instance\.waypoints\[1\]\.windw: unknown key .*; did you mean 'window'\?$"):
        plan_from_data(plan, "p")


def test_non_mapping_data_rejected() -> None:
    with pytest.raises(InstanceError, match="expected a mapping at the top level, got int"):
        instance_from_data(3, "x")


# ----------------------------------------------------------------------------- good paths


def test_yaml_and_json_give_equal_models(tmp_path: Path) -> None:
    data = yaml.safe_load(GOOD_YAML)
    a = load_instance(_write(tmp_path, "a.yaml", GOOD_YAML))
    b = load_instance(_write(tmp_path, "b.json", json.dumps(data)))
    c = load_instance(_write(tmp_path, "c.yaml", json.dumps(data, indent=2)))  # JSON text, .yaml
    assert isinstance(a, Instance)
    assert a == b == c
    assert a.vehicles[1].heading == 370.0
    assert a.waypoints[2].t_end == float("inf")
    assert a.relative[1].lo == float("-inf") and a.relative[1].hi == 2.0


def test_defaults_filled_on_dump() -> None:
    inst = instance_from_data(
        {
            "size": [10, 20],
            "vehicles": [{"id": "v", "start": [0, 0], "heading": 0, "speed": 1, "turn_radius": 1}],
            "waypoints": [{"id": "w", "center": [5, 5], "radius": 1}],
            "cost": {"base": 2, "gaussians": [{"center": [1, 1], "height": 3, "sigma": 4}]},
        }
    )
    d = instance_to_data(inst)
    assert d["name"] is None and d["units"] is None
    assert d["size"] == [10.0, 20.0]
    w = d["waypoints"][0]
    assert w["window"] == [0.0, None]
    assert w["heading"] == [0.0, 360.0]
    assert w["forbidden_vehicles"] == []
    g = d["cost"]["gaussians"][0]
    assert g["sigma"] == [4.0, 4.0]
    assert g["correlation"] == 0.0
    assert d["relative"] == [] and d["keepouts"] == []
    assert d["objective"] == {"makespan_weight": 0.0}
    # Aliases on output: the relative constraint's key is `from`, not `from_`.
    inst2 = instance_from_data(
        {
            **d,
            "waypoints": d["waypoints"] + [{"id": "u", "center": [1, 1], "radius": 0}],
            "relative": [{"from": "w", "to": "u"}],
        }
    )
    assert instance_to_data(inst2)["relative"] == [
        {"from": "w", "to": "u", "min": None, "max": None}
    ]


def test_round_trip(tmp_path: Path) -> None:
    inst = load_instance(_write(tmp_path, "a.yaml", GOOD_YAML))
    data = instance_to_data(inst)
    again = load_instance(_write(tmp_path, "dump.json", json.dumps(data)))
    assert again == inst
    again_yaml = load_instance(_write(tmp_path, "dump.yaml", yaml.safe_dump(data)))
    assert again_yaml == inst
    assert instance_to_data(again) == data


def test_load_any_tells_plan_from_instance(tmp_path: Path) -> None:
    inst = load_instance(_write(tmp_path, "a.yaml", GOOD_YAML))
    plan = {
        "format": PLAN_FORMAT,
        "instance": instance_to_data(inst),
        "status": "infeasible",
        "objective": 0,
        "cost": 0,
        "makespan": 0,
        "unassigned": ["w1", {"waypoint": "w2", "reason": "window"}, "w3"],
        "vehicles": [{"id": v.id, "visits": [], "path": [], "cost": 0, "makespan": 0} for v in inst.vehicles],
    }
    got = load_any(_write(tmp_path, "p.json", json.dumps(plan)))
    assert isinstance(got, Plan)
    assert got.instance == inst
    assert [u.waypoint for u in got.unassigned] == ["w1", "w2", "w3"]
    assert isinstance(load_any(_write(tmp_path, "i.yaml", GOOD_YAML)), Instance)
    # A tampered embedded instance is named as such.
    plan["instance"]["vehicles"][0]["speed"] = 0
    with pytest.raises(PlanError, match=r"p2\.json: instance\.vehicles\[0\]\.speed"):
        load_any(_write(tmp_path, "p2.json", json.dumps(plan)))
    with pytest.raises(PlanError, match=r"instance\.vehicles\[0\]\.speed"):
        plan_from_data(plan)


@pytest.mark.parametrize("suffix", [".yaml", ".yml"])
def test_a_yaml_plan_reads_back_as_the_same_plan(tmp_path: Path, suffix: str) -> None:
    plan = load_plan(EXAMPLE_PLAN)
    # Ids the YAML reader would take for something else unless they are quoted.
    text = plan_to_json(plan)
    for old, new in (('"w1"', '"1e3"'), ('"w2"', '"yes"'), ('"w3"', '"12:30"'), ('"uav1"', '"0x1F"'), ('"w4"', '"null"')):
        text = text.replace(old, new)
    plan = plan_from_data(json.loads(text))
    path = _write(tmp_path, f"plan{suffix}", plan_to_yaml(plan))
    assert not path.read_text().lstrip().startswith("{")  # YAML, not JSON under another name
    assert load_plan(path) == plan
    assert load_any(path) == plan
    assert plan_to_json(load_plan(path)) == plan_to_json(plan)


@pytest.mark.parametrize(("target", "formats", "want"), [
    ("plan.json", PLAN_FORMATS, "json"),
    ("plan.yaml", PLAN_FORMATS, "yaml"),
    ("out/plan.YML", PLAN_FORMATS, "yaml"),
    ("-", PLAN_FORMATS, "json"),
    ("/dev/null", PLAN_FORMATS, "json"),  # a device has no extension of its own
    ("/dev/stdout", PLAN_FORMATS, "json"),
    ("timing.json", REPORT_FORMATS, "json"),
    ("-", REPORT_FORMATS, "json"),
])  # fmt: skip
def test_an_output_file_is_written_as_its_extension_says(target: str, formats: dict, want: str) -> None:
    assert output_format("--out", target, formats) == want


@pytest.mark.parametrize(("target", "formats", "rule"), [
    ("plan.kml", PLAN_FORMATS, "must end in .json, .yaml or .yml"),
    ("plan.txt", PLAN_FORMATS, "must end in .json, .yaml or .yml"),
    ("plan", PLAN_FORMATS, "must end in .json, .yaml or .yml"),
    ("timing.yaml", REPORT_FORMATS, "must end in .json"),
])  # fmt: skip
def test_an_output_file_of_another_kind_is_refused(target: str, formats: dict, rule: str) -> None:
    with pytest.raises(UsageError) as info:
        output_format("--report", target, formats)
    assert str(info.value) == f"--report: {target!r} {rule} (or be - for standard output)"


def test_load_from_stdin(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    ref = load_instance(_write(tmp_path, "a.yaml", GOOD_YAML))
    monkeypatch.setattr(sys, "stdin", _Stdin(GOOD_YAML.encode()))
    assert load_instance("-") == ref
    monkeypatch.setattr(sys, "stdin", _Stdin(json.dumps(yaml.safe_load(GOOD_YAML)).encode()))
    assert load_instance("-") == ref
    monkeypatch.setattr(sys, "stdin", _Stdin((BAD / "window_start_after_end.yaml").read_bytes()))
    with pytest.raises(InstanceError, match=r"^<stdin>: waypoints\[0\]\.window: start 50"):
        load_instance("-")
    monkeypatch.setattr(sys, "stdin", _Stdin(b""))
    with pytest.raises(InputError, match="^<stdin>: empty file$"):
        load_instance("-")


def test_yaml_exponent_numbers_are_numbers() -> None:
    # PyYAML (YAML 1.1) would read these as strings; an instance must read them like JSON does.
    d = parse_document("a: [1e3, 1.5e3, -2E-3, .5e1, 1.0e+3, 7, 0.25]\nb: 1e\n", "x.yaml")
    assert d == {"a": [1000.0, 1500.0, -0.002, 5.0, 1000.0, 7, 0.25], "b": "1e"}
    inst = instance_from_data(
        parse_document(GOOD_YAML.replace("speed: 120", "speed: 1.2e2"), "x.yaml")
    )
    assert inst.vehicles[0].speed == 120.0


def test_yaml_merge_keys_may_be_overridden() -> None:
    text = """\
size: [100, 100]
defaults: &plane {heading: 0, speed: 10, turn_radius: 1}
"""
    body = """\
vehicles:
  - {<<: *plane, id: a, start: [1, 1]}
  - {<<: *plane, id: b, start: [2, 2], speed: 12}
cost: {base: 1}
"""
    d = parse_document(text + body, "m.yaml")
    del d["defaults"]
    inst = instance_from_data(d)
    assert [v.speed for v in inst.vehicles] == [10.0, 12.0]
    with pytest.raises(InputError, match="duplicate key 'speed'"):
        parse_document("v: {<<: {a: 1}, speed: 1, speed: 2}\n", "m.yaml")


@pytest.mark.parametrize("key", ["unassigned", "vehicles[0].visits", "vehicles[0].path"])
def test_a_plan_must_have_every_field(tmp_path: Path, key: str) -> None:
    # The contract: "Everything here is required". A plan missing `unassigned`, `visits` or
    # `path` is unreadable, not silently empty.
    inst = load_instance(_write(tmp_path, "a.yaml", GOOD_YAML))
    plan = {
        "format": PLAN_FORMAT, "instance": instance_to_data(inst), "status": "infeasible",
        "objective": 0, "cost": 0, "makespan": 0, "unassigned": [w.id for w in inst.waypoints],
        "vehicles": [{"id": v.id, "visits": [], "path": [], "cost": 0, "makespan": 0} for v in inst.vehicles],
    }  # fmt: skip
    plan_from_data(plan)
    if key == "unassigned":
        del plan["unassigned"]
    else:
        del plan["vehicles"][0][key.split(".")[1]]
    with pytest.raises(PlanError, match=re.escape(key) + ": required field is missing"):
        plan_from_data(plan)


def test_a_plan_for_an_instance_and_an_instance_for_a_plan_are_named(tmp_path: Path) -> None:
    inst_path = _write(tmp_path, "a.yaml", GOOD_YAML)
    inst = load_instance(inst_path)
    plan = {"format": PLAN_FORMAT, "instance": instance_to_data(inst), "status": "infeasible"}
    with pytest.raises(InstanceError, match=r"p\.json: this is a plan file \(format 'wamp-plan/1'\), not an instance"):
        load_instance(_write(tmp_path, "p.json", json.dumps(plan)))
    with pytest.raises(PlanError, match=r"a\.yaml: this is an instance file, not a plan"):
        load_plan(inst_path)


def test_writing_through_a_link_keeps_the_link(tmp_path: Path) -> None:
    from wamp_cli.files import write_text_atomic

    target = tmp_path / "target.json"
    target.write_text("old")
    target.chmod(0o640)
    link = tmp_path / "link.json"
    link.symlink_to("target.json")
    write_text_atomic(link, "new")
    assert link.is_symlink() and target.read_text() == "new"
    assert target.stat().st_mode & 0o777 == 0o640  # a replaced file keeps its permissions
    dangling = tmp_path / "dangling.json"
    dangling.symlink_to("made.json")
    write_text_atomic(dangling, "made")
    assert dangling.is_symlink() and (tmp_path / "made.json").read_text() == "made"


def test_writing_to_a_pipe_writes_into_it(tmp_path: Path) -> None:
    # Devices and pipes (/dev/null, /dev/stdout, a FIFO) cannot be renamed over: a rename would
    # replace the device node by an ordinary file.
    import os
    import stat
    import threading

    from wamp_cli.files import write_text_atomic

    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    got: list[bytes] = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_bytes()), daemon=True)
    reader.start()
    write_text_atomic(fifo, "through the pipe")
    reader.join(timeout=30)
    assert got == [b"through the pipe"]
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fifo"]  # no temporary file left


def test_unwritable_paths_are_output_errors(tmp_path: Path) -> None:
    from wamp_cli.errors import OutputError
    from wamp_cli.files import write_bytes_atomic

    (tmp_path / "afile").write_text("x")
    with pytest.raises(OutputError, match="is a folder"):
        write_bytes_atomic(tmp_path, b"x")
    with pytest.raises(OutputError, match="a file is in the way"):
        write_bytes_atomic(tmp_path / "afile" / "p.json", b"x")
    write_bytes_atomic(tmp_path / "new" / "deeper" / "p.json", b"x")  # missing folders are made
    assert (tmp_path / "new" / "deeper" / "p.json").read_bytes() == b"x"


def test_writing_to_an_inherited_descriptor_keeps_the_shells_file(tmp_path: Path) -> None:
    # `-o /dev/stdout` after `>> log`: the plan goes to the descriptor the shell opened (so it
    # appends), never a new file renamed over the old one.

    from wamp_cli.files import write_text_atomic

    log = tmp_path / "log.txt"
    log.write_text("earlier\n")
    inode = log.stat().st_ino
    with open(log, "a") as fh:
        link = tmp_path / "fdlink"
        link.symlink_to(f"/proc/self/fd/{fh.fileno()}")
        write_text_atomic(link, "plan\n")
        write_text_atomic(f"/dev/fd/{fh.fileno()}", "again\n")
    assert log.read_text() == "earlier\nplan\nagain\n"
    assert log.stat().st_ino == inode and link.is_symlink()


@pytest.mark.parametrize(("name", "message"), [
    ("", "the output path is empty"),
    ("f.json/", "names a folder"),
    (".", "is a folder"),
    ("afile/p.json", "a file is in the way"),
    ("afile/deeper/p.json", "a file is in the way"),
])  # fmt: skip
def test_output_paths_are_checked_before_any_work(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                  name: str, message: str) -> None:  # fmt: skip
    from wamp_cli.errors import OutputError
    from wamp_cli.files import check_output_path

    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_text("x")
    with pytest.raises(OutputError, match=re.escape(message)):
        check_output_path(name)
    check_output_path("new/folder/p.json")  # fine, and nothing is made
    assert not (tmp_path / "new").exists()
