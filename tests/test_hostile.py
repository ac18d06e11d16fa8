"""Hostile input through the real command line: one line on stderr and exit 2, never a traceback.

Each case runs `python -m wamp_cli solve|validate ...` in a subprocess and checks the exit code,
that standard error holds exactly one line (starting with "error: "), that no traceback leaks
out, and that the answer comes quickly (< 5 s wall, to tolerate CI noise, most of it the
interpreter's start-up; the reading and refusal themselves are held to under a second of CPU by
`test_rejection_takes_well_under_a_second`). tests/test_files.py covers the bad-instance corpus
at the Python level; here a representative subset goes through the CLI, plus malformed and
tampered plans for `wamp validate`, plans with finite but astronomically large computed numbers
(readable: exit 1 with the violations listed, not exit 2), plus extreme but *valid* instances
that `wamp solve` must answer with a plan that validates (exit 0/1), never exit 2 or a crash.
"""

from __future__ import annotations

import copy
import json
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import pytest

from wamp_cli.errors import WampError
from wamp_cli.files import load_instance, plan_to_json
from wamp_cli.generate import planted

ROOT = Path(__file__).resolve().parent.parent
# Wall-clock guard against a hang only (typically ~0.5 s: the interpreter start-up; under a
# parallel test run on 2 cores several seconds). That reading and refusing take under a second
# is checked on CPU time, in-process, below.
LIMIT = 30.0
# The many small CLI runs of one group go in parallel, one per core (each is timed on its own).
WORKERS = max(2, os.cpu_count() or 2)

GOOD = {
    "name": "hostile-base",
    "size": [100, 100],
    "vehicles": [
        {"id": "v1", "start": [10, 10], "heading": 0, "speed": 10, "turn_radius": 1},
        {"id": "v2", "start": [90, 90], "heading": 180, "speed": 12, "turn_radius": 1.5},
    ],
    "waypoints": [
        {"id": "w1", "center": [50, 50], "radius": 1, "window": [0, 20]},
        {"id": "w2", "center": [30, 70], "radius": 0.5, "heading": [350, 10]},
    ],
    "relative": [{"from": "w1", "to": "w2", "min": 0}],
    "cost": {"base": 1, "gaussians": [{"center": [40, 40], "height": 5, "sigma": 10}]},
    "keepouts": [[[60, 20], [80, 20], [70, 35]]],
}

GOOD_YAML = """\
name: hostile-base
size: [100, 100]
vehicles:
  - {id: v1, start: [10, 10], heading: 0, speed: 10, turn_radius: 1}
  - {id: v2, start: [90, 90], heading: 180, speed: 12, turn_radius: 1.5}
waypoints:
  - {id: w1, center: [50, 50], radius: 1, window: [0, 20]}
  - {id: w2, center: [30, 70], radius: 0.5, heading: [350, 10]}
relative:
  - {from: w1, to: w2, min: 0}
cost:
  base: 1
  gaussians: [{center: [40, 40], height: 5, sigma: 10}]
keepouts:
  - [[60, 20], [80, 20], [70, 35]]
"""


def run_cli(*args: str, stdin: bytes | None = None, timeout: float = 60) -> tuple[subprocess.CompletedProcess, float]:
    t0 = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, "-m", "wamp_cli", *args],
        input=stdin if stdin is not None else b"",
        capture_output=True,
        timeout=timeout,
        cwd=ROOT,
    )
    return proc, time.perf_counter() - t0


def run_many(jobs: dict[str, Any]) -> dict[str, Any]:
    """Run callables in parallel (they start subprocesses); their results by key."""
    with ThreadPoolExecutor(WORKERS) as pool:
        futures = {k: pool.submit(fn) for k, fn in jobs.items()}
        return {k: f.result() for k, f in futures.items()}


def assert_one_line_exit_2(proc: subprocess.CompletedProcess, seconds: float) -> str:
    err = proc.stderr.decode("utf-8", "replace")
    out = proc.stdout.decode("utf-8", "replace")
    assert "Traceback" not in err and "Traceback" not in out, err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert proc.returncode == 2, f"exit {proc.returncode}, stderr: {err!r}"
    assert len(lines) == 1, f"expected one line on stderr, got {len(lines)}: {err!r}"
    assert lines[0].startswith("error: "), lines[0]
    assert seconds < LIMIT, f"took {seconds:.2f} s"
    return lines[0]


def _dump(data: object) -> bytes:
    return json.dumps(data).encode()


def _with(path: list, value: object, base: dict | None = None) -> dict:
    """A deep copy of `base` (GOOD) with the element at `path` set to `value` (`...` deletes it)."""
    d = copy.deepcopy(GOOD if base is None else base)
    node = d
    for key in path[:-1]:
        node = node[key]
    if value is ...:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return d


def _bomb() -> bytes:
    lines = ['a0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for i in range(1, 10):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]")
    lines.append("size: *a9")
    return ("\n".join(lines) + "\n").encode()


# ----------------------------------------------------------------------------- hostile instance files

GOOD_JSON = _dump(GOOD)
HOSTILE_INSTANCES: dict[str, tuple[str, bytes]] = {
    # truncated
    "truncated_json": (".json", GOOD_JSON[: len(GOOD_JSON) // 2]),
    "truncated_json_one_byte": (".json", b"{"),
    "truncated_yaml_mid_line": (".yaml", GOOD_YAML.encode()[: GOOD_YAML.index("turn_radius: 1.5") + 5]),
    "truncated_yaml_mid_flow": (".yaml", GOOD_YAML.encode()[: GOOD_YAML.index("[350, 10]") + 4]),
    # binary
    "binary_with_nul": (".yaml", bytes(range(256)) * 4),
    "binary_no_nul_not_utf8": (".json", bytes(range(128, 256)) * 8),
    "png_header": (".yaml", b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR"),
    "utf16_yaml": (".yaml", GOOD_YAML.encode("utf-16")),
    "lone_surrogate_escape": (".json", b'{"size": [100, 100], "name": "\\ud800", "vehicles": 1}'),
    # YAML bombs and tricks
    "yaml_bomb": (".yaml", _bomb()),
    "yaml_recursive_alias": (".yaml", b"size: &s [100, *s]\n"),
    "yaml_two_documents": (".yaml", (GOOD_YAML + "---\n" + GOOD_YAML).encode()),
    "yaml_python_tag": (".yaml", b"size: !!python/object/apply:os.system ['true']\n"),
    "yaml_binary_tag": (".yaml", b"size: !!binary aGVsbG8=\n"),
    "yaml_list_as_key": (".yaml", b"? [a, b]\n: 1\n"),
    "yaml_tab_indent": (".yaml", b"size:\n\t- 100\n"),
    # duplicate keys
    "duplicate_key_yaml": (".yaml", (GOOD_YAML + "size: [50, 50]\n").encode()),
    "duplicate_key_json_nested": (".json", GOOD_JSON.replace(b'"speed": 10,', b'"speed": 10, "speed": 11,', 1)),
    # NaN / inf
    "yaml_nan": (".yaml", GOOD_YAML.replace("heading: 0,", "heading: .nan,").encode()),
    "yaml_inf": (".yaml", GOOD_YAML.replace("speed: 10,", "speed: .inf,").encode()),
    "yaml_minus_inf_window": (".yaml", GOOD_YAML.replace("window: [0, 20]", "window: [-.inf, 20]").encode()),
    "json_nan": (".json", GOOD_JSON.replace(b'"heading": 0', b'"heading": NaN', 1)),
    "json_infinity": (".json", GOOD_JSON.replace(b'"speed": 10', b'"speed": Infinity', 1)),
    "json_1e999": (".json", GOOD_JSON.replace(b'"speed": 10', b'"speed": 1e999', 1)),
    # astronomically large
    "json_1e308": (".json", GOOD_JSON.replace(b'"radius": 1,', b'"radius": 1e308,', 1)),
    "json_10_pow_400": (".json", GOOD_JSON.replace(b'"speed": 10', b'"speed": 1' + b"0" * 400, 1)),
    "json_5000_digits": (".json", GOOD_JSON.replace(b'"speed": 10', b'"speed": 1' + b"0" * 5000, 1)),
    "yaml_1e400": (".yaml", GOOD_YAML.replace("size: [100, 100]", "size: [1e400, 100]").encode()),
    "size_above_limit": (".json", _dump(_with(["size"], [2e9, 100]))),
    # empty lists and values
    "vehicles_empty": (".json", _dump(_with(["vehicles"], []))),
    "size_empty": (".json", _dump(_with(["size"], []))),
    "start_empty": (".json", _dump(_with(["vehicles", 0, "start"], []))),
    "keepout_empty": (".json", _dump(_with(["keepouts"], [[]]))),
    "window_empty": (".json", _dump(_with(["waypoints", 0, "window"], []))),
    "heading_range_empty": (".json", _dump(_with(["waypoints", 0, "heading"], []))),
    "empty_object": (".json", b"{}"),
    "empty_file": (".yaml", b""),
    "whitespace_file": (".yaml", b"  \n\t\n"),
    "null_document": (".yaml", b"null\n"),
    "scalar_document": (".yaml", b"42\n"),
    # non-string ids
    "vehicle_id_int": (".json", _dump(_with(["vehicles", 0, "id"], 1))),
    "vehicle_id_null": (".json", _dump(_with(["vehicles", 0, "id"], None))),
    "waypoint_id_bool": (".json", _dump(_with(["waypoints", 0, "id"], True))),
    "waypoint_id_list": (".json", _dump(_with(["waypoints", 0, "id"], ["w1"]))),
    "waypoint_id_object": (".json", _dump(_with(["waypoints", 0, "id"], {"id": "w1"}))),
    "waypoint_id_float_yaml": (".yaml", GOOD_YAML.replace("{id: w1,", "{id: 1.5,").encode()),
    "forbidden_id_int": (".json", _dump(_with(["waypoints", 0, "forbidden_vehicles"], [1]))),
    "relative_from_int": (".json", _dump(_with(["relative", 0, "from"], 1))),
    # wrong kinds of thing
    "top_level_list": (".json", b"[1, 2, 3]"),
    "plan_given_as_instance": (".json", b'{"format": "wamp-plan/1", "status": "complete"}'),
    "number_as_string": (".yaml", GOOD_YAML.replace("speed: 10,", "speed: '10',").encode()),
    "bool_as_number": (".yaml", GOOD_YAML.replace("speed: 10,", "speed: true,").encode()),
}


@pytest.fixture(scope="module")
def hostile_solves(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    folder = tmp_path_factory.mktemp("hostile")
    jobs = {}
    for case, (suffix, content) in HOSTILE_INSTANCES.items():
        path = folder / f"{case}{suffix}"
        path.write_bytes(content)
        out = folder / f"{case}.plan.json"
        jobs[case] = lambda path=path, out=out: (
            *run_cli("solve", str(path), "-o", str(out), "--max-iterations", "5"), path, out)
    return run_many(jobs)


@pytest.mark.parametrize("case", sorted(HOSTILE_INSTANCES))
def test_solve_rejects_hostile_instance(case: str, hostile_solves: dict[str, Any]) -> None:
    proc, dt, path, out = hostile_solves[case]
    line = assert_one_line_exit_2(proc, dt)
    assert str(path) in line
    assert not out.exists(), "no plan may be written for bad input"


@pytest.mark.parametrize("case", ["truncated_json", "binary_with_nul", "yaml_bomb", "json_nan", "vehicle_id_int", "empty_file"])
def test_solve_rejects_hostile_stdin(case: str) -> None:
    _suffix, content = HOSTILE_INSTANCES[case]
    proc, dt = run_cli("solve", "-", "--max-iterations", "5", stdin=content)
    line = assert_one_line_exit_2(proc, dt)
    assert "<stdin>" in line
    assert proc.stdout == b""


@pytest.mark.parametrize("case", ["truncated_json", "binary_with_nul", "yaml_bomb", "duplicate_key_yaml", "top_level_list"])
def test_validate_rejects_hostile_file(case: str, tmp_path: Path) -> None:
    suffix, content = HOSTILE_INSTANCES[case]
    path = tmp_path / f"{case}{suffix}"
    path.write_bytes(content)
    proc, dt = run_cli("validate", str(path))
    assert_one_line_exit_2(proc, dt)


def test_rejection_takes_well_under_a_second(tmp_path: Path) -> None:
    """The CLI's time above includes starting the interpreter; the reading and the refusal
    themselves must take under a second each (CPU time, so a busy machine does not matter)."""
    slow = {}
    for case, (suffix, content) in HOSTILE_INSTANCES.items():
        path = tmp_path / f"{case}{suffix}"
        path.write_bytes(content)
        t0 = time.process_time()
        with pytest.raises(WampError):
            load_instance(path)
        dt = time.process_time() - t0
        if dt >= 1.0:
            slow[case] = dt
    assert slow == {}


def test_missing_file_and_directory(tmp_path: Path) -> None:
    for cmd in ("solve", "validate"):
        assert_one_line_exit_2(*run_cli(cmd, str(tmp_path / "nope.json")))
        assert_one_line_exit_2(*run_cli(cmd, str(tmp_path)))


def test_larger_than_the_size_limit(tmp_path: Path) -> None:
    path = tmp_path / "big.yaml"
    with path.open("wb") as fh:
        fh.write(b"# " + b"x" * (65 * 1024 * 1024) + b"\n")
    assert "MiB" in assert_one_line_exit_2(*run_cli("solve", str(path)))


def test_empty_waypoints_is_fine(tmp_path: Path) -> None:
    """The README allows an empty waypoint list: a complete, empty plan (not a rejection)."""
    path = tmp_path / "empty.json"
    path.write_bytes(_dump(_with(["relative"], [], _with(["waypoints"], []))))
    out = tmp_path / "plan.json"
    proc, _ = run_cli("solve", str(path), "-o", str(out), "--max-iterations", "5")
    assert proc.returncode == 0, proc.stderr
    assert json.loads(out.read_text())["status"] == "complete"


# ----------------------------------------------------------------------------- plans


@pytest.fixture(scope="module")
def plan_data() -> dict:
    _inst, plan = planted(2, 4, 3)
    return json.loads(plan_to_json(plan))


def _plan_file(tmp_path: Path, data: object, name: str = "plan.json") -> Path:
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else json.dumps(data), encoding="utf-8")
    return path


def test_good_plan_is_valid(plan_data: dict, tmp_path: Path) -> None:
    proc, _ = run_cli("validate", str(_plan_file(tmp_path, plan_data)))
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_tampered_instance_made_invalid(plan_data: dict, tmp_path: Path) -> None:
    bad = copy.deepcopy(plan_data)
    bad["instance"]["waypoints"][1]["window"] = [5.0, 1.0]  # start after end
    line = assert_one_line_exit_2(*run_cli("validate", str(_plan_file(tmp_path, bad))))
    assert "instance.waypoints[1].window" in line


def test_tampered_instance_differs_from_file(plan_data: dict, tmp_path: Path) -> None:
    inst_path = tmp_path / "inst.json"
    inst_path.write_text(json.dumps(plan_data["instance"]), encoding="utf-8")
    # The original passes the comparison ...
    proc, _ = run_cli("validate", str(_plan_file(tmp_path, plan_data, "orig.json")), "--instance", str(inst_path))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    # ... a valid but different embedded instance does not.
    for path, value in ((["waypoints", 1, "window"], [0.0, 99.0]), (["vehicles", 0, "speed"], 104.4),
                        (["keepouts"], []), (["name"], "other")):
        bad = copy.deepcopy(plan_data)
        bad["instance"] = _with(path, value, plan_data["instance"])
        line = assert_one_line_exit_2(*run_cli("validate", str(_plan_file(tmp_path, bad)), "--instance", str(inst_path)))
        assert "differs" in line


def _mut(plan: dict, path: list, value: object) -> dict:
    return _with(path, value, plan)


MALFORMED_PLANS = {
    "missing_format": (["format"], ...),
    "missing_instance": (["instance"], ...),
    "missing_status": (["status"], ...),
    "missing_objective": (["objective"], ...),
    "missing_vehicles": (["vehicles"], ...),
    "missing_vehicle_cost": (["vehicles", 0, "cost"], ...),
    "missing_visit_time": (["vehicles", 0, "visits", 0, "time"], ...),
    "missing_segment_length": (["vehicles", 0, "path", 0, "length"], ...),
    "missing_segment_type": (["vehicles", 0, "path", 0, "type"], ...),
    "missing_arc_turn": (["vehicles", 0, "path", 0, "turn"], ...),
    "segment_type_curve": (["vehicles", 0, "path", 1, "type"], "curve"),
    "segment_type_number": (["vehicles", 0, "path", 1, "type"], 1),
    "line_with_turn": (["vehicles", 0, "path", 1, "turn"], "left"),
    "negative_line_length": (["vehicles", 0, "path", 1, "length"], -1.0),
    "negative_arc_length": (["vehicles", 0, "path", 0, "length"], -0.5),
    "zero_arc_radius": (["vehicles", 0, "path", 0, "radius"], 0),
    "turn_up": (["vehicles", 0, "path", 0, "turn"], "up"),
    "format_v2": (["format"], "wamp-plan/2"),
    "format_empty": (["format"], ""),
    "format_number": (["format"], 1),
    "status_done": (["status"], "done"),
    "heading_string_segment": (["vehicles", 0, "path", 0, "start", 2], "33.9"),
    "heading_string_pose": (["vehicles", 0, "visits", 0, "pose", 2], "north"),
    "pose_two_numbers": (["vehicles", 0, "visits", 0, "pose"], [1.0, 2.0]),
    "time_string": (["vehicles", 0, "visits", 0, "time"], "0.5"),
    "time_null": (["vehicles", 0, "visits", 0, "time"], None),
    "cost_bool": (["cost"], True),
    "vehicles_object": (["vehicles"], {"uav1": {}}),
    "vehicle_list": (["vehicles", 0], ["uav1", [], []]),
    "segment_list": (["vehicles", 0, "path", 0], [151.82, 114.13, 33.9]),
    "visits_object": (["vehicles", 0, "visits"], {"w1": 0.5}),
    "path_null": (["vehicles", 0, "path"], None),
    "instance_list": (["instance"], []),
    "instance_string": (["instance"], "instances/example.yaml"),
    "unknown_top_key": (["comment"], "hello"),
    "unknown_segment_key": (["vehicles", 0, "path", 1, "curvature"], 0),
    "unassigned_number": (["unassigned"], [5]),
    "unassigned_object_id_int": (["unassigned"], [{"waypoint": 3, "reason": "x"}]),
    "unassigned_not_list": (["unassigned"], "w1"),
    "visit_waypoint_empty": (["vehicles", 0, "visits", 0, "waypoint"], ""),
    "vehicle_id_int": (["vehicles", 0, "id"], 7),
}


@pytest.fixture(scope="module")
def malformed_validations(plan_data: dict, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    folder = tmp_path_factory.mktemp("malformed")
    jobs = {}
    for case, (path, value) in MALFORMED_PLANS.items():
        file = _plan_file(folder, _mut(plan_data, path, value), f"{case}.json")
        jobs[case] = lambda file=file: run_cli("validate", str(file))
    return run_many(jobs)


@pytest.mark.parametrize("case", sorted(MALFORMED_PLANS))
def test_validate_rejects_malformed_plan(case: str, malformed_validations: dict[str, Any]) -> None:
    proc, dt = malformed_validations[case]
    assert_one_line_exit_2(proc, dt)
    assert proc.stdout == b""


# Finite but astronomically large numbers where a plan reports what it computed (times, lengths,
# costs): the contract caps input numbers at 1e9, not these, so the plan is readable and the
# validator lists what is wrong with it (exit 1), rather than refusing to read it (exit 2).
HUGE_PLANS = {
    "time_huge": ((["vehicles", 0, "visits", 0, "time"], 1e300), "[path-short]"),
    "time_max_float": ((["vehicles", 0, "visits", 0, "time"], 1.7976931348623157e308), "[path-short]"),
    "line_length_huge": ((["vehicles", 0, "path", 1, "length"], 1e300), "[map]"),
    "arc_length_huge": ((["vehicles", 0, "path", 0, "length"], 1e300), "[heading-jump]"),
    "cost_huge": ((["vehicles", 0, "cost"], 1e300), "[cost]"),
    "objective_huge": ((["objective"], -1e300), "[objective]"),
    "makespan_huge": ((["makespan"], 1e300), "[makespan]"),
    "segment_start_huge": ((["vehicles", 0, "path", 1, "start", 0], 5e9), "[gap]"),
    "pose_huge": ((["vehicles", 0, "visits", 0, "pose", 1], -1e300), "[pose]"),
    "pose_heading_huge": ((["vehicles", 0, "visits", 0, "pose", 2], 1e300), "[heading-range]"),
}


@pytest.fixture(scope="module")
def huge_validations(plan_data: dict, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    folder = tmp_path_factory.mktemp("huge")
    jobs = {}
    for case, ((path, value), _rule) in HUGE_PLANS.items():
        file = _plan_file(folder, _mut(plan_data, path, value), f"{case}.json")
        jobs[case] = lambda file=file: run_cli("validate", str(file))
    return run_many(jobs)


@pytest.mark.parametrize("case", sorted(HUGE_PLANS))
def test_validate_lists_violations_of_huge_finite_numbers(case: str, huge_validations: dict[str, Any]) -> None:
    proc, dt = huge_validations[case]
    out = proc.stdout.decode("utf-8", "replace")
    err = proc.stderr.decode("utf-8", "replace")
    assert "Traceback" not in err and "internal error" not in err, err
    assert proc.returncode == 1, f"exit {proc.returncode}: {err!r}"
    assert err.strip() == "", err
    assert HUGE_PLANS[case][1] in out, out
    assert out.splitlines()[-1].startswith("invalid: "), out
    assert dt < LIMIT, f"took {dt:.2f} s"


@pytest.mark.parametrize("text", ["[]", "[{}]", "\"plan\"", "{\"format\": \"wamp-plan/1\"}", "{\"a\": NaN}"])
def test_validate_rejects_non_plans(text: str, tmp_path: Path) -> None:
    assert_one_line_exit_2(*run_cli("validate", str(_plan_file(tmp_path, text))))


def test_validate_rejects_nan_in_plan(plan_data: dict, tmp_path: Path) -> None:
    text = json.dumps(plan_data).replace('"objective": ', '"objective": NaN, "x": ', 1)
    assert_one_line_exit_2(*run_cli("validate", str(_plan_file(tmp_path, text))))
    text = json.dumps(plan_data).replace('"cost": ', '"cost": 1e999, "y": ', 1)
    assert_one_line_exit_2(*run_cli("validate", str(_plan_file(tmp_path, text))))


def test_validate_plan_from_stdin(plan_data: dict) -> None:
    proc, _ = run_cli("validate", "-", stdin=json.dumps(plan_data).encode())
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert_one_line_exit_2(*run_cli("validate", "-", stdin=json.dumps(plan_data).encode()[:-40]))


# ----------------------------------------------------------------------------- extreme but valid

def _single(size: float, start: float, speed: float, turn: float, center: float, radius: float, **extra) -> dict:
    d = {
        "size": [size, size],
        "vehicles": [{"id": "v", "start": [start, start], "heading": 0, "speed": speed, "turn_radius": turn}],
        "waypoints": [{"id": "w", "center": [center, center], "radius": radius}],
        "cost": {"base": 1},
    }
    d.update(extra)
    return d


EXTREME_VALID = {
    "map_1e9_turn_radius_1": _single(1e9, 10, 10, 1, 5e8, 1),
    "map_1e9_turn_radius_1e-9": _single(1e9, 10, 1e9, 1e-9, 5e8, 1),
    "map_1e-6": _single(1e-6, 0, 1, 1e-9, 1e-6, 0),
    "speed_1e-9": _single(100, 10, 1e-9, 1, 50, 1),  # arrival at ~5.6e10 > 1e9
    "base_cost_1e8": {**_single(100, 10, 1, 1, 90, 1), "cost": {"base": 1e8}},  # cost ~8e9 > 1e9
    "makespan_weight_1e9": _single(100, 10, 1, 1, 90, 1, objective={"makespan_weight": 1e9}),
    "gaussian_height_1e9": {**_single(100, 10, 1, 1, 90, 1), "cost": {"base": 1, "gaussians": [{"center": [50, 50], "height": 1e9, "sigma": 1e9}]}},
    "window_at_1e9": {**_single(100, 10, 1, 1, 90, 1), "waypoints": [{"id": "w", "center": [90, 90], "radius": 1, "window": [1e9, 1e9]}]},
    # Pre-computation once cut lines into length / sigma pieces: MemoryError, int64 overflow.
    "gaussian_sigma_1e-6": {**_single(100, 10, 10, 1, 50, 1), "cost": {"base": 1, "gaussians": [{"center": [40, 40], "height": 5, "sigma": 1e-6}]}},
    "gaussian_sigma_1e-300": {**_single(100, 10, 10, 1, 50, 1), "cost": {"base": 1, "gaussians": [{"center": [40, 40], "height": 5, "sigma": 1e-300}]}},
}


def _solve_then_validate(path: Path, out: Path) -> tuple[Any, float, Any]:
    proc, dt = run_cli("solve", str(path), "-o", str(out), "--max-iterations", "20", "--time-limit", "5")
    check = run_cli("validate", str(out), "--instance", str(path))[0] if proc.returncode in (0, 1) else None
    return proc, dt, check


@pytest.fixture(scope="module")
def extreme_solves(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    folder = tmp_path_factory.mktemp("extreme")
    jobs = {}
    for case, data in EXTREME_VALID.items():
        path = folder / f"{case}.json"
        path.write_bytes(_dump(data))
        jobs[case] = lambda path=path, out=folder / f"{case}.plan.json": _solve_then_validate(path, out)
    return run_many(jobs)


@pytest.mark.parametrize("case", sorted(EXTREME_VALID))
def test_solve_extreme_valid_instance(case: str, extreme_solves: dict[str, Any]) -> None:
    """Valid instances at the edge of the number range: the input is good, so the answer is a
    plan (exit 0 or 1) that `wamp validate --instance` accepts; never exit 2, an internal error
    or a traceback."""
    proc, dt, check = extreme_solves[case]
    err = proc.stderr.decode("utf-8", "replace")
    assert "Traceback" not in err and "internal error" not in err, err
    assert proc.returncode in (0, 1), err
    assert dt < 30, f"took {dt:.1f} s"
    out = check.stdout.decode("utf-8", "replace")
    assert check.returncode == proc.returncode, out + check.stderr.decode("utf-8", "replace")
    assert out.splitlines()[-1].startswith("valid: "), out


# Bad option values and unwritable outputs: one line naming the option (or path), exit 2.
BAD_OPTIONS = {
    "surrogate_unknown": (["--surrogate", "foo"], "'--surrogate': 'foo' is not one of"),
    "seed_not_a_number": (["--seed", "abc"], "'--seed'"),
    "seed_negative": (["--seed", "-1"], "--seed: -1 must be a whole number >= 0"),
    "cell_size_zero": (["--cell-size", "0"], "--cell-size: 0.0 must be a positive"),
    "time_limit_negative": (["--time-limit", "-1"], "--time-limit: -1.0 must be a positive"),
    "time_limit_nan": (["--time-limit", "nan"], "--time-limit: nan must be a positive"),
    "max_iterations_zero": (["--max-iterations", "0"], "--max-iterations: 0 must be at least 1"),
    "effort_zero": (["--effort", "0"], "--effort: 0.0 must be a number above 0 and at most 1000"),
    "effort_inf": (["--effort", "inf"], "--effort: inf must be a number above 0"),
    "stop_unknown": (["--stop", "never"], "'--stop': 'never' is not one of"),
    "sequencer_unknown": (["--sequencer", "ga"], "'--sequencer': 'ga' is not one of"),
    "makespan_weight_huge": (["--makespan-weight", "2e9"], "--makespan-weight: 2000000000.0 must be a number from 0"),
    "cell_size_beyond_the_map": (["--cell-size", "1e200"], "--cell-size: 1e+200 is larger than the map (200 x 200)"),
    "out_ends_in_a_slash": (["-o", "x.json/"], "x.json/: names a folder"),
    "out_empty": (["-o", ""], "the output path is empty"),
    "out_is_a_folder": (["-o", "."], ".: is a folder"),
    "out_under_a_file": (["-o", "README.md/p.json"], "cannot make the folder 'README.md': a file is in the way"),
    "report_under_a_file": (["-o", "-", "--report", "README.md/r.json"], "a file is in the way"),
    "out_kml": (["-o", "plan.kml"], "--out: 'plan.kml' must end in .json, .yaml or .yml (or be - for standard output)"),
    "out_no_extension": (["-o", "plan"], "--out: 'plan' must end in .json, .yaml or .yml"),
    "report_yaml": (["-o", "-", "--report", "timing.yaml"], "--report: 'timing.yaml' must end in .json"),
}


@pytest.fixture(scope="module")
def bad_option_solves() -> dict[str, Any]:
    jobs = {case: (lambda args=args: run_cli("solve", "instances/example.yaml", "--max-iterations", "5", *args))
            for case, (args, _) in BAD_OPTIONS.items()}  # fmt: skip
    jobs["missing_argument"] = lambda: run_cli("solve")
    jobs["unknown_command"] = lambda: run_cli("bogus")
    jobs["schema_kind"] = lambda: run_cli("schema", "foo")
    return run_many(jobs)


@pytest.mark.parametrize("case", sorted(BAD_OPTIONS) + ["missing_argument", "unknown_command", "schema_kind"])
def test_bad_options_get_one_line(case: str, bad_option_solves: dict[str, Any]) -> None:
    proc, dt = bad_option_solves[case]
    line = assert_one_line_exit_2(proc, dt)
    want = {"missing_argument": "Missing argument 'instance'", "unknown_command": "No such command 'bogus'",
            "schema_kind": "'foo' is not one of 'instance', 'plan'"}.get(case) or BAD_OPTIONS[case][1]  # fmt: skip
    assert want in line, line
