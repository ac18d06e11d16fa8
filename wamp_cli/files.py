"""Reading instances and plans (YAML or JSON, a path or '-'), writing plans (JSON or YAML, as
the file's extension says) and writing files atomically.

Every failure becomes one `WampError` line that names the field path, the value and the rule.
The YAML reader is the safe loader plus two guards: duplicate keys are errors, and a document
whose aliases would expand to more than `MAX_NODES` nodes (a "YAML bomb") is refused.
"""

from __future__ import annotations

import difflib
import json
import os
import re
import stat
import sys
import tempfile
import types
from pathlib import Path
from typing import Annotated, Any, Union, get_args, get_origin

import yaml
from pydantic import BaseModel, ValidationError

from .errors import InputError, InstanceError, OutputError, PlanError, UsageError
from .model import Instance, Plan

MAX_BYTES = 64 * 1024 * 1024
MAX_NODES = 2_000_000


def read_text(source: str | Path) -> tuple[str, str]:
    """Return (text, display name) of a file, or of standard input for '-'."""
    if str(source) == "-":
        data = sys.stdin.buffer.read(MAX_BYTES + 1)
        name = "<stdin>"
    else:
        path = Path(source)
        name = str(path)
        try:
            if path.is_dir():
                raise InputError(f"{name}: is a directory, expected a file")
            with path.open("rb") as fh:
                data = fh.read(MAX_BYTES + 1)
        except FileNotFoundError:
            raise InputError(f"{name}: no such file") from None
        except PermissionError:
            raise InputError(f"{name}: permission denied") from None
        except OSError as exc:
            raise InputError(f"{name}: cannot read ({exc.strerror})") from None
    if len(data) > MAX_BYTES:
        raise InputError(f"{name}: larger than {MAX_BYTES // (1024 * 1024)} MiB")
    if b"\x00" in data:
        raise InputError(f"{name}: binary data (a NUL byte), expected YAML or JSON text")
    try:
        return data.decode("utf-8"), name
    except UnicodeDecodeError as exc:
        raise InputError(f"{name}: not UTF-8 text (bad byte at offset {exc.start})") from None


def parse_document(text: str, name: str) -> Any:
    """Parse YAML or JSON text into plain Python data."""
    stripped = text.lstrip()
    if not stripped:
        raise InputError(f"{name}: empty file")
    if name.endswith(".json") or stripped.startswith("{"):
        try:
            return json.loads(text, object_pairs_hook=_no_duplicate_pairs, parse_constant=_no_constant)
        except json.JSONDecodeError as exc:
            raise InputError(f"{name}: line {exc.lineno} column {exc.colno}: invalid JSON ({exc.msg})") from None
        except ValueError as exc:
            raise InputError(f"{name}: {exc}") from None
        except RecursionError:
            raise InputError(f"{name}: nested too deeply") from None
    return _load_yaml(text, name)


def _no_duplicate_pairs(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in pairs:
        if k in out:
            raise ValueError(f"duplicate key {k!r}; each key may appear once")
        out[k] = v
    return out


def _no_constant(token: str) -> Any:
    raise ValueError(f"{token} is not a finite number; JSON numbers must be finite")


class _SafeLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # type: ignore[misc]
    """The safe loader, refusing duplicate mapping keys: libyaml's parser where PyYAML was built
    with it (much faster on large instances), else PyYAML's own."""


def _construct_key(loader: _SafeLoader, key_node: yaml.Node, deep: bool) -> Any:
    key = loader.construct_object(key_node, deep=deep)
    try:
        hash(key)
    except TypeError:
        raise yaml.constructor.ConstructorError(
            None, None, "a mapping key must be a plain value", key_node.start_mark
        ) from None
    return key


def _construct_mapping(loader: _SafeLoader, node: yaml.MappingNode, deep: bool = False) -> dict:
    # Only keys written in this mapping must be unique; keys merged in with `<<` are defaults
    # that written keys override (among merged mappings the first wins).
    own = [pair for pair in node.value if pair[0].tag != "tag:yaml.org,2002:merge"]
    loader.flatten_mapping(node)
    out: dict[Any, Any] = {}
    for key_node, value_node in node.value[: len(node.value) - len(own)]:
        key = _construct_key(loader, key_node, deep)
        if key not in out:
            out[key] = loader.construct_object(value_node, deep=deep)
    written: set[Any] = set()
    for key_node, value_node in own:
        key = _construct_key(loader, key_node, deep)
        if key in written:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {key!r}; each key may appear once", key_node.start_mark
            )
        written.add(key)
        out[key] = loader.construct_object(value_node, deep=deep)
    return out


_SafeLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
# PyYAML follows YAML 1.1, where 1e3 and 1.5e3 are strings; read them as numbers like JSON does.
_EXPONENT_FLOAT = re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$")
_SafeLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    _EXPONENT_FLOAT,
    list("-+.0123456789"),
)


def _expanded_size(node: yaml.Node, memo: dict[int, int]) -> int:
    """Nodes the document would have with every alias expanded (memoised, so bombs are cheap)."""
    key = id(node)
    if key in memo:
        return memo[key]
    memo[key] = 1  # guards against recursive aliases
    total = 1
    if isinstance(node, yaml.SequenceNode):
        total += sum(_expanded_size(n, memo) for n in node.value)
    elif isinstance(node, yaml.MappingNode):
        total += sum(_expanded_size(k, memo) + _expanded_size(v, memo) for k, v in node.value)
    memo[key] = min(total, MAX_NODES + 1)
    return memo[key]


def _load_yaml(text: str, name: str) -> Any:
    loader = _SafeLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise InputError(f"{name}: empty document")
        if _expanded_size(node, {}) > MAX_NODES:
            raise InputError(
                f"{name}: aliases expand to more than {MAX_NODES} nodes (a YAML bomb?); refused"
            )
        return loader.construct_document(node)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"line {mark.line + 1} column {mark.column + 1}: " if mark else ""
        raise InputError(f"{name}: {where}invalid YAML ({exc.problem or exc.context})") from None
    except yaml.YAMLError as exc:
        raise InputError(f"{name}: invalid YAML ({exc})") from None
    except (ValueError, OverflowError) as exc:  # a scalar the constructor cannot build
        raise InputError(f"{name}: invalid YAML value ({exc})") from None
    except RecursionError:
        raise InputError(f"{name}: nested too deeply") from None
    finally:
        loader.dispose()


def format_loc(loc: tuple[Any, ...]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


def _short(value: Any, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


MAX_ERRORS_SHOWN = 20  # a file with thousands of bad entries still gets a line one can read


def describe_validation_error(exc: ValidationError, prefix: str = "", model: type[BaseModel] | None = None) -> str:
    """One line for a pydantic ValidationError: every error, separated by `; `.

    Each names the field path, the value and the rule. An unknown key comes first: it is
    usually a typo, which also explains a field reported missing (then left out), and
    `model` (the model validated) lets it suggest the nearest key allowed at that level.
    Past `MAX_ERRORS_SHOWN` errors the line ends with how many more there are.
    """
    errors = exc.errors(include_url=False)
    errors.sort(key=lambda e: e["type"] != "extra_forbidden")  # stable: otherwise pydantic's order
    texts: list[str] = []
    explained: set[tuple[Any, ...]] = set()  # locations of errors another one's text covers
    for error in errors:
        loc = tuple(error["loc"])
        if loc in explained:
            continue
        if error["type"] == "too_short" and any(tuple(e["loc"][: len(loc)]) == loc != tuple(e["loc"]) for e in errors):
            continue  # "at least 1 item after validation, not 0": its items' own errors say why
        text, covers = _describe_error(error, errors, model)
        explained.update(covers)
        if prefix:
            text = f"{prefix}.{text}" if error["loc"] else f"{prefix}: {text}"
        if text not in texts:  # the members of a union can tell the same thing twice
            texts.append(text)
    shown = texts[:MAX_ERRORS_SHOWN]
    if len(texts) > len(shown):
        shown.append(f"and {len(texts) - len(shown)} more errors")
    return "; ".join(shown)


def _describe_error(
    error: Any, errors: list[Any], model: type[BaseModel] | None
) -> tuple[str, set[tuple[Any, ...]]]:
    """The text of one pydantic error, and the locations of the other errors it explains."""
    loc = tuple(p for p in error["loc"] if not (isinstance(p, str) and p in {"line", "arc"}))
    path = format_loc(loc)
    msg = error["msg"]
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    kind, ctx = error["type"], error.get("ctx") or {}
    parent = tuple(error["loc"][:-1])
    covers: set[tuple[Any, ...]] = set()
    if kind == "missing" and loc and isinstance(loc[-1], int):  # a short fixed-size list: [x, y]
        text = f"{format_loc(loc[:-1])}: needs more values (got {_short(error['input'])})"
        # The list's other missing values are this same error.
        covers = {tuple(e["loc"]) for e in errors if e["type"] == "missing" and tuple(e["loc"][:-1]) == parent}
    elif kind == "missing":
        text = f"{path}: required field is missing"
    elif kind == "too_short":
        n = ctx.get("min_length")
        text = f"{path}: needs at least {n} item{'s' if n != 1 else ''} (got {_short(error['input'])})"
    elif kind == "too_long":
        n = ctx.get("max_length")
        text = f"{path}: takes at most {n} item{'s' if n != 1 else ''} (got {_short(error['input'])})"
    elif kind in ("tuple_type", "list_type"):
        text = f"{path}: must be a list (got {_short(error['input'])})"
    elif kind == "extra_forbidden":
        key = str(error["loc"][-1])
        missing = [str(e["loc"][-1]) for e in errors if e["type"] == "missing" and tuple(e["loc"][:-1]) == parent]
        # A required key that is missing is the likeliest meaning; then any key allowed there.
        allowed = _keys_at(model, parent) if model is not None else []
        close = difflib.get_close_matches(key, missing, n=1) or difflib.get_close_matches(key, allowed, n=1)
        if close:
            hint = f"did you mean {close[0]!r}?"
        elif allowed:
            hint = f"the keys allowed here are {', '.join(allowed)}"
        else:
            hint = "check the spelling"
        text = f"{path}: unknown key (value {_short(error['input'])}); {hint}"
        if close:
            covers = {parent + (close[0],)}
    elif kind == "value_error":
        # Our own rules already state the value in the message.
        text = f"{path}: {msg}" if path else msg
    else:
        text = f"{path}: {msg} (got {_short(error['input'])})"
    return text, covers


def _keys_at(model: type[BaseModel], loc: tuple[Any, ...]) -> list[str]:
    """The keys a mapping at pydantic error location `loc` inside `model` may have: each
    field's alias where it has one (`from`), else its name."""
    kinds: list[Any] = [model]
    for part in loc:
        inner: list[Any] = []
        for kind in kinds:
            if isinstance(part, int) and get_origin(kind) in (tuple, list):
                args = get_args(kind)
                if get_origin(kind) is list or (len(args) == 2 and args[1] is Ellipsis):
                    inner.extend(_members(args[0]))
                elif part < len(args):
                    inner.extend(_members(args[part]))
            elif isinstance(part, str) and isinstance(kind, type) and issubclass(kind, BaseModel):
                for name, field in kind.model_fields.items():
                    if part in (name, field.alias):
                        inner.extend(_members(field.annotation))
        if inner or isinstance(part, int):
            kinds = inner
        # else: a union member's tag in the location (`line`, `arc`), not a key; stay put
    return [
        field.alias or name
        for kind in kinds
        if isinstance(kind, type) and issubclass(kind, BaseModel)
        for name, field in kind.model_fields.items()
    ]


def _members(annotation: Any) -> list[Any]:
    """The types a value of `annotation` may have, `Annotated` and unions taken apart."""
    origin = get_origin(annotation)
    if origin is Annotated:
        return _members(get_args(annotation)[0])
    if origin in (Union, types.UnionType):
        return [m for arg in get_args(annotation) for m in _members(arg)]
    return [annotation]


def _validate(model: type[BaseModel], data: Any, name: str, error: type, what: str) -> Any:
    if not isinstance(data, dict):
        raise error(f"{name}: expected a mapping at the top level, got {type(data).__name__}")
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise error(f"{name}: {describe_validation_error(exc, model=model)}") from None
    except RecursionError:
        raise error(f"{name}: {what} nested too deeply") from None


def instance_from_data(data: Any, name: str = "instance") -> Instance:
    if isinstance(data, dict) and "format" in data and "size" not in data:  # a plan has no top-level size
        raise InstanceError(
            f"{name}: this is a plan file (format {_short(data['format'])}), not an instance; "
            "give the instance it was made from (a plan carries it under its `instance` key)"
        )
    return _validate(Instance, data, name, InstanceError, "instance")


def load_instance(source: str | Path) -> Instance:
    """Read and validate an instance file ('-' for standard input)."""
    text, name = read_text(source)
    return instance_from_data(parse_document(text, name), name)


def plan_from_data(data: Any, name: str = "plan") -> Plan:
    if isinstance(data, dict) and "format" not in data and "size" in data:  # every instance has a size
        raise PlanError(
            f"{name}: this is an instance file, not a plan (a plan starts with "
            '"format": "wamp-plan/1"); `wamp solve` makes a plan from it'
        )
    if isinstance(data, dict) and "instance" in data:
        # Name an invalid embedded instance as such: it is tampered, not merely a bad plan.
        try:
            Instance.model_validate(data["instance"])
        except ValidationError as exc:
            raise PlanError(f"{name}: {describe_validation_error(exc, prefix='instance', model=Instance)}") from None
    return _validate(Plan, data, name, PlanError, "plan")


def load_plan(source: str | Path) -> Plan:
    text, name = read_text(source)
    return plan_from_data(parse_document(text, name), name)


def load_any(source: str | Path) -> Instance | Plan:
    """An instance or a plan, told apart by the plan's `format` key."""
    text, name = read_text(source)
    data = parse_document(text, name)
    if isinstance(data, dict) and "format" in data:
        return plan_from_data(data, name)
    return instance_from_data(data, name)


def instance_to_data(instance: Instance) -> dict[str, Any]:
    return instance.model_dump(mode="json", by_alias=True)


def plan_to_json(plan: Plan) -> str:
    return json.dumps(plan.model_dump(mode="json", by_alias=True), indent=1) + "\n"


class _SafeDumper(getattr(yaml, "CSafeDumper", yaml.SafeDumper)):  # type: ignore[misc]
    """The safe dumper, quoting every string that `_SafeLoader` would read as something else
    (an id `1e3`, which it reads as a number)."""


_SafeDumper.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    _EXPONENT_FLOAT,
    list("-+.0123456789"),
)


def plan_to_yaml(plan: Plan) -> str:
    """The plan file as YAML: the same document as `plan_to_json`, which `load_plan` reads back
    to an equal plan (every float written as its shortest exact form)."""
    data = plan.model_dump(mode="json", by_alias=True)
    return yaml.dump(data, Dumper=_SafeDumper, sort_keys=False, default_flow_style=None, width=100, allow_unicode=True)


# What an output file's extension asks for; the first is also what a stream gets.
PLAN_FORMATS = {".json": "json", ".yaml": "yaml", ".yml": "yaml"}
REPORT_FORMATS = {".json": "json"}


def output_format(option: str, target: str | Path, formats: dict[str, str]) -> str:
    """The format, one of `formats`' values, that the output file `target` asks for by its
    extension. Standard output (`-`) and what has no extension of its own, a descriptor
    (`/dev/stdout`, `/dev/fd/3`) or an existing device or FIFO (`/dev/null`), get the first.
    Any other name is a `UsageError` naming `option`, the value and the rule: a plan written
    as JSON to `plan.kml` is a surprise, so it is refused before any work is done."""
    ext = Path(target).suffix.lower()
    if ext in formats:
        return formats[ext]
    if str(target) == "-" or _is_stream(target):
        return next(iter(formats.values()))
    names = list(formats)
    either = names[0] if len(names) == 1 else f"{', '.join(names[:-1])} or {names[-1]}"
    raise UsageError(f"{option}: {str(target)!r} must end in {either} (or be - for standard output)")


def _is_stream(target: str | Path) -> bool:
    if _inherited_fd(target) is not None:
        return True
    try:
        mode = os.stat(target).st_mode
    except OSError:
        return False
    return not stat.S_ISREG(mode) and not stat.S_ISDIR(mode)


def write_text_atomic(target: str | Path, text: str) -> None:
    """`write_bytes_atomic` of UTF-8 text; '-' writes to standard output."""
    if str(target) == "-":
        if sys.stdout is None:
            raise OutputError("-: standard output is closed")
        sys.stdout.write(text)
        sys.stdout.flush()
        return
    write_bytes_atomic(target, text.encode("utf-8"))


def write_bytes_atomic(target: str | Path, data: bytes) -> None:
    """Write a file via a temporary file in the same folder and a rename: never a torn file.

    - A symbolic link stays a link: the file it points to is written.
    - `/dev/stdout`, `/dev/stderr`, `/dev/fd/N` and `/proc/self/fd/N` (or a link to one) write
      to this process's descriptor, as the shell set it up (appending after `>>`).
    - A device or pipe (`/dev/null`, a FIFO) cannot be renamed over; it is written to directly
      (a FIFO blocks until something reads it, as with the shell's `>`).
    - Missing folders are made. A replaced file keeps its permissions; a new one gets those of
      a plainly created file (0o666 less the umask; mkstemp alone would make it private). A file
      this process may not write is refused, as the shell's `>` refuses it; a writable file in a
      folder this process may not write is written in place.
    - A path that cannot be written is an `OutputError` naming it, never a traceback
      (`check_output_path` finds most of them before any work is done).
    """
    if str(target) == "-":
        if sys.stdout is None:
            raise OutputError("-: standard output is closed")
        sys.stdout.buffer.write(data)
        sys.stdout.flush()
        return
    check_output_path(target)
    fd = _inherited_fd(target)
    if fd is not None:
        try:
            with os.fdopen(os.dup(fd), "wb") as fh:
                fh.write(data)
        except OSError as exc:
            raise OutputError(f"{target}: cannot write there: {exc.strerror or exc}") from None
        return
    try:
        st = os.stat(target)  # through any links
    except (FileNotFoundError, NotADirectoryError):
        st = None
    except OSError as exc:
        raise OutputError(f"{target}: cannot write there: {exc.strerror or exc}") from None
    if st is not None and not stat.S_ISREG(st.st_mode):
        _write_in_place(target, data)
        return
    path = Path(os.path.realpath(target)) if os.path.islink(target) else Path(target)
    folder = path.parent if str(path.parent) else Path(".")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except (FileExistsError, NotADirectoryError):
        raise OutputError(f"{target}: cannot make the folder {str(folder)!r}: a file is in the way") from None
    except OSError as exc:
        raise OutputError(f"{target}: cannot make the folder {str(folder)!r}: {exc.strerror or exc}") from None
    mode = stat.S_IMODE(st.st_mode) if st is not None else 0o666 & ~_umask()
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
    except PermissionError:
        if st is not None:  # a writable file in a folder we may not write: in place, like `>`
            _write_in_place(target, data)
            return
        raise OutputError(f"{target}: cannot write in {str(folder)!r}: permission denied") from None
    except OSError as exc:
        raise OutputError(f"{target}: cannot write in {str(folder)!r}: {exc.strerror or exc}") from None
    try:
        os.fchmod(fd, mode)
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(exc, OSError):
            raise OutputError(f"{target}: cannot write there: {exc.strerror or exc}") from None
        raise


def check_output_path(target: str | Path) -> None:
    """Raise `OutputError` when `target` clearly cannot be written: empty, ending in a slash, a
    folder, a file this process may not write, or a file where a folder should be. Nothing is
    created; commands call it before their work, so that a typo does not cost a whole solve."""
    name = str(target)
    if name == "-":
        return
    if name == "":
        raise OutputError("the output path is empty; give a file name or - for standard output")
    if name.endswith(os.sep) or name.endswith("/."):
        raise OutputError(f"{name}: names a folder; give the name of a file to write")
    if _inherited_fd(target) is not None:
        return
    try:
        st = os.stat(target)
    except (FileNotFoundError, NotADirectoryError):
        st = None
    except OSError as exc:
        raise OutputError(f"{name}: cannot write there: {exc.strerror or exc}") from None
    if st is not None:
        if stat.S_ISDIR(st.st_mode):
            raise OutputError(f"{name}: is a folder; give the name of a file to write")
        if not os.access(target, os.W_OK):
            raise OutputError(f"{name}: cannot write there: permission denied")
        return
    path = Path(os.path.realpath(target)) if os.path.islink(target) else Path(target)
    folder = path.parent if str(path.parent) else Path(".")
    while True:  # the nearest existing folder on the way must be a folder we may write in
        try:
            fst = os.stat(folder)
        except (FileNotFoundError, NotADirectoryError):
            if folder.parent == folder:
                return
            folder = folder.parent
            continue
        except OSError as exc:
            raise OutputError(f"{name}: cannot write there: {exc.strerror or exc}") from None
        if not stat.S_ISDIR(fst.st_mode):
            raise OutputError(f"{name}: cannot make the folder {str(folder)!r}: a file is in the way")
        if not os.access(folder, os.W_OK | os.X_OK):
            raise OutputError(f"{name}: cannot write in {str(folder)!r}: permission denied")
        return


_FD_PATH = re.compile(r"/(?:dev/fd|proc/self/fd|proc/(\d+)/fd)/(\d+)")
_STD_PATHS = {"/dev/stdin": 0, "/dev/stdout": 1, "/dev/stderr": 2}


def _inherited_fd(target: str | Path) -> int | None:
    """This process's descriptor that `target` names (`/dev/stdout`, `/dev/fd/N`,
    `/proc/self/fd/N`, or a chain of links ending in one), else None."""
    path = os.path.abspath(str(target))
    for _ in range(40):  # the kernel's own limit on a chain of links
        if path in _STD_PATHS:
            return _STD_PATHS[path]
        m = _FD_PATH.fullmatch(path)
        if m and (m.group(1) is None or int(m.group(1)) == os.getpid()):
            return int(m.group(2))
        try:
            link = os.readlink(path)
        except OSError:
            return None
        path = os.path.normpath(os.path.join(os.path.dirname(path), link))
    return None


def _write_in_place(target: str | Path, data: bytes) -> None:
    try:
        with open(target, "wb") as fh:
            fh.write(data)
    except OSError as exc:
        raise OutputError(f"{target}: cannot write there: {exc.strerror or exc}") from None


def _umask() -> int:
    # Linux exposes it without the set-and-restore race; elsewhere fall back to the usual 022.
    try:
        with open("/proc/self/status", encoding="ascii") as fh:
            for line in fh:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    return 0o022
