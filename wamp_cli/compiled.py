"""The compiled kernels: written for Numba, run as machine code built ahead of time.

Hot loops run compiled where a measurement showed it pays (docs/design.md): the grid searches
of the pre-computation (`precompute.searches`), the error functions of its line integrals
(`geometry.normal`), the Dubins words (`geometry.dubins`), the route tables and grids, the
STN check, the `greedy` surrogate and the tours' local search of the sequencer
(`sequencer.segments`, `sequencer.grids`, `sequencer.stn`, `sequencer.surrogates`,
`sequencer.tour`, `sequencer.turn_polish`),
the timetable's legs, LP and turn allowances (`timetable.legs`, `timetable.lp`,
`timetable.turns`), and the router's cost rates and grid descent (`router.pieces`,
`router.grid_astar`). Each of those modules
marks its kernels with `@kernel` (Numba's nopython functions), lists those it calls from
Python in `KERNELS`, and warms them (`warm()`: one call on tiny inputs of exactly the types
the solver passes).

How they run, decided once per process by `load()` (or a kernel's first call):

- **Ahead of time** (the default): one extension module holds every kernel, built by Numba's
  `numba.pycc` for this machine's CPU from the types `warm()` passes (`build()`), and kept in
  `__pycache__` beside this module, or in the user's cache directory when that is read-only
  (or in `WAMP_KERNELS_DIR`), under a name made of the kernels' sources, the CPU and the
  versions of Python, NumPy and Numba.
  Loading it takes a millisecond and does not import Numba at all: Numba's import and set-up
  were most of a short solve's start-up (docs/design.md, "Kernels built ahead of time"). A
  call checks its arguments' types against the signatures built (the extension would
  misread others) and hands any other types to Numba's JIT (`fallbacks` counts them).
- **Just in time**, with Numba's disk cache, where the extension cannot be built or loaded (no
  C and C++ compiler, say: the failure is remembered beside where the extension would be, with
  the tools found, and tried again when they change) or where `WAMP_KERNELS=jit` asks for it.

Either way the first run on a machine compiles (once; `Load.compiled` says so), and the planner
starts the solve's clock afterwards: the time limit is never spent on compiling. `load()` runs
before the pre-computation forks, so the children inherit the kernels.

`skip_blas_check()`, which `wamp solve` calls first, keeps Numba's set-up from importing
scipy.linalg where Numba is used (docs/design.md, "Start-up").
"""

from __future__ import annotations

import hashlib
import importlib.machinery
import importlib.util
import json
import os
import re
import shutil
import sys
import tempfile
import time
import types
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

# The modules that hold kernels, in pipeline order (under wamp_cli).
KERNEL_MODULES = ("precompute.searches", "geometry.normal", "geometry.dubins", "sequencer.segments",
                  "sequencer.grids", "sequencer.stn", "sequencer.surrogates", "sequencer.tour", "timetable.legs",
                  "timetable.lp", "timetable.turns", "sequencer.turn_polish", "router.pieces", "router.grid_astar")  # fmt: skip
PACKAGE = Path(__file__).resolve().parent
MODE_VARIABLE = "WAMP_KERNELS"  # "jit": Numba's JIT instead of the extension built ahead of time
FOLDER_VARIABLE = "WAMP_KERNELS_DIR"  # where the extension is kept, instead of the default folders
KEEP_BUILDS = 3  # extensions of other digests kept in a folder (other checkouts or environments sharing it)


@dataclass(frozen=True)
class Load:
    seconds: float  # what `load()` took in this process
    compiled: bool  # whether some kernel had to be compiled (no usable extension or disk cache)


class Kernel:
    """A function written for Numba's nopython mode (`@kernel`), run compiled: by the extension
    built ahead of time where its types match one of the signatures built, else by Numba's JIT.

    Calls from Python go through `__call__`; calls between kernels are compiled into each other
    (in either mode), so helpers called only by other kernels are never run from Python.
    """

    def __init__(self, function: Callable, options: dict[str, Any]):
        self.py_func = function
        self.options = options
        self.name = f"{function.__module__.removeprefix('wamp_cli.').replace('.', '_')}__{function.__name__}"
        self.__name__, self.__qualname__, self.__doc__ = function.__name__, function.__qualname__, function.__doc__
        self.__module__ = function.__module__
        self._dispatcher: Any = None
        self._native: list[tuple[Callable, Callable[[tuple], bool]]] = []  # (built function, accepts args)
        self._run: Callable = self._first_call
        self.recorded: list[tuple] = []  # record mode (`build()`): the argument types of calls from Python
        _KERNELS.append(self)
        if _state.mode is not None:
            self._bind()

    def __call__(self, *args: Any) -> Any:
        return self._run(*args)

    def __repr__(self) -> str:
        return f"<kernel {self.__module__}.{self.__name__}>"

    @property
    def signatures(self) -> list[tuple]:
        """The argument types this kernel runs compiled for without compiling again."""
        if _state.mode == "aot" and self._native:
            return list(_state.signatures.get(self.name, []))
        return list(self._dispatcher.signatures) if self._dispatcher is not None else []

    def dispatcher(self) -> Any:
        """Numba's JIT dispatcher of this kernel (made on first use; compiles on its first call
        with new types, or loads from Numba's disk cache). Kernels it calls are those kernels'
        dispatchers, so that Numba compiles them into it."""
        if self._dispatcher is None:
            _import_numba()
            import numba

            scope = dict(self.py_func.__globals__)
            f = types.FunctionType(self.py_func.__code__, scope, self.py_func.__name__, self.py_func.__defaults__,
                                   self.py_func.__closure__)  # fmt: skip
            f.__qualname__, f.__doc__ = self.py_func.__qualname__, self.py_func.__doc__
            self._dispatcher = numba.njit(cache=True, **self.options)(f)
            # Numba reads the globals when it compiles: by then they are dispatchers (the kernels
            # call each other in cycles, so each dispatcher exists before its scope is filled).
            for key, value in list(scope.items()):
                if isinstance(value, Kernel):
                    scope[key] = value.dispatcher()
        return self._dispatcher

    def _first_call(self, *args: Any) -> Any:
        _choose_mode()
        return self._run(*args)

    def _bind(self) -> None:
        """Route calls as the process's mode says (after `_choose_mode`)."""
        if _state.mode == "record":
            self._run = self._record
            return
        self._native = [(getattr(_state.extension, f"{self.name}__{i}"), _accepts(signature))
                        for i, signature in enumerate(_state.specs.get(self.name, []))] if _state.mode == "aot" else []  # fmt: skip
        if not self._native:
            self._run = self._jit
        elif len(self._native) == 1:
            native, accepts = self._native[0]

            def run(*args: Any) -> Any:
                return native(*args) if accepts(args) else self._fallback(args)

            self._run = run
        else:
            self._run = self._checked

    def _checked(self, *args: Any) -> Any:
        for native, accepts in self._native:
            if accepts(args):
                return native(*args)
        return self._fallback(args)

    def _fallback(self, args: tuple) -> Any:
        fallbacks[self.name] += 1
        return self.dispatcher()(*args)

    def _jit(self, *args: Any) -> Any:
        if _state.mode == "aot":  # called from Python, but no warm-up passed it: not in the extension
            fallbacks[self.name] += 1
        self._run = self.dispatcher()
        return self._run(*args)

    def _record(self, *args: Any) -> Any:
        """Record mode (`build()`): the types of calls from Python, then the function itself run
        as Python (kernels it calls run as Python too, unrecorded)."""
        if _state.depth == 0:
            import numba

            signature = tuple(numba.typeof(a) for a in args)
            if signature not in self.recorded:
                self.recorded.append(signature)
        _state.depth += 1
        try:
            return self.py_func(*args)
        finally:
            _state.depth -= 1


def kernel(function: Callable | None = None, **options: Any) -> Any:
    """Mark a function as a compiled kernel: `@kernel`, or `@kernel(inline="always")` with
    Numba's options (`cache=True` is always on)."""
    if function is None:
        return lambda f: kernel(f, **options)
    return Kernel(function, options)


class _State:
    mode: str | None = None  # None (not chosen yet), "aot", "jit" or "record"
    extension: ModuleType | None = None
    specs: dict[str, list[list]] = {}  # kernel name -> the argument specs of each signature built
    signatures: dict[str, list[str]] = {}  # kernel name -> the signatures built, as Numba prints them
    depth = 0  # record mode: calls between kernels
    skip_blas = False  # `skip_blas_check()` was called


_state = _State()
_KERNELS: list[Kernel] = []
fallbacks: Counter[str] = Counter()  # calls with types the extension was not built for, per kernel


def modules() -> list[ModuleType]:
    """The modules that hold compiled kernels, in pipeline order (imported here, not at the top:
    `wamp_cli.compiled` stays cheap to import)."""
    from importlib import import_module

    return [import_module(f"wamp_cli.{name}") for name in KERNEL_MODULES]


def kernels() -> list[Kernel]:
    """Every kernel that Python calls (each module's `KERNELS`)."""
    return [k for module in modules() for k in module.KERNELS]


# --- the extension built ahead of time -------------------------------------------------------


def _digest() -> str:
    """What the extension depends on: the sources of the kernels' modules, of the package modules
    they import from (whose constants a kernel may read: Numba freezes globals into the machine
    code) and of this one, and the versions of Python, NumPy and Numba (Numba's read from its files:
    importing it is what is avoided)."""
    files = {PACKAGE / "compiled.py"}
    for name in KERNEL_MODULES:
        path = PACKAGE / (name.replace(".", "/") + ".py")
        files.add(path)
        for dots, module in re.findall(r"^from (\.+)([\w.]*) import", path.read_text(), re.MULTILINE):
            base = path.parent
            for _ in range(len(dots) - 1):
                base = base.parent
            target = base.joinpath(*module.split(".")) if module else base
            files.update(p for p in (target.with_suffix(".py"), target / "__init__.py") if p.is_file())
    h = hashlib.sha256()
    for path in sorted(files):
        h.update(path.relative_to(PACKAGE).as_posix().encode() + b"\0" + path.read_bytes())
    numba = importlib.util.find_spec("numba")  # found, not imported
    if numba is not None and numba.origin:
        version_file = Path(numba.origin).parent / "_version.py"
        h.update(version_file.read_bytes() if version_file.is_file() else numba.origin.encode())
    h.update(f"{sys.version}|{np.__version__}|{sys.platform}|{_cpu()}".encode())
    return h.hexdigest()[:16]


def _cpu() -> str:
    """The CPU the extension is built for (`target_cpu = "host"`: its instruction set), so that a
    folder shared between machines does not hand one machine another's code."""
    import platform

    described = [os.environ.get("NUMBA_CPU_NAME", ""), os.environ.get("NUMBA_CPU_FEATURES", ""),
                 platform.machine()]  # fmt: skip
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith(("model name", "flags", "Features", "CPU part")):
                    described.append(line.strip())
                elif not line.strip():  # the first processor's block is enough
                    break
    except OSError:
        pass
    return "|".join(described)


def _folders() -> list[Path]:
    """Where the extension is looked for, and built into (the first writable one): the folder
    `WAMP_KERNELS_DIR` names, else `__pycache__` beside this module, then the user's cache."""
    if os.environ.get(FOLDER_VARIABLE):
        return [Path(os.environ[FOLDER_VARIABLE])]
    cache = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "wamp"
    return [PACKAGE / "__pycache__", cache]


def _writable(folder: Path) -> bool:
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:
        return False
    return os.access(folder, os.W_OK)


def _build_folder() -> Path | None:
    """The first writable folder of `_folders()`: where a build, its lock and its failure go."""
    return next((f for f in _folders() if _writable(f)), None)


def _extension_path(folder: Path, name: str) -> Path:
    return folder / (name + importlib.machinery.EXTENSION_SUFFIXES[0])


def _open_extension(name: str) -> bool:
    """Load the extension `name` with its signatures, if it is there; whether it was."""
    for folder in _folders():
        path, specs = _extension_path(folder, name), folder / f"{name}.json"
        if path.exists() and specs.exists():
            spec = importlib.util.spec_from_file_location(name, path)
            module = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(module)
            described = json.loads(specs.read_text())
            _state.extension, _state.specs, _state.signatures = module, described["specs"], described["signatures"]
            return True
    return False


def _failed_marker(name: str) -> Path | None:
    """The record of a failed build of `name` with the tools this machine has now (installing a
    compiler makes the next solve try again)."""
    for folder in _folders():
        marker = folder / f"{name}.failed"
        try:
            if marker.exists() and marker.read_text().splitlines()[:1] == [_tools()]:
                return marker
        except (OSError, UnicodeDecodeError):
            continue
    return None


def _tools() -> str:
    """The compilers and headers a build would use, as one line."""
    import sysconfig

    c = shutil.which(os.environ.get("CC", "cc")) or shutil.which("gcc")
    cxx = shutil.which(os.environ.get("CXX", "c++")) or shutil.which("g++")
    headers = Path(sysconfig.get_paths()["include"], "Python.h")
    return f"tools: cc={c} c++={cxx} Python.h={headers if headers.is_file() else None}"


def can_build() -> bool:
    """A C and a C++ compiler and Python's headers are there (numba.pycc compiles Numba's runtime,
    which is C++, and links the extension with them)."""
    return "=None" not in _tools()


def build(name: str | None = None) -> Path:
    """Build the extension for this machine (about a minute of one core): the kernels' argument
    types recorded while every module's `warm()` runs them as Python, then each kernel compiled
    by numba.pycc for each recorded signature, written to a temporary folder and moved into
    place (another process building at the same time only replaces it with the same)."""
    import warnings

    _import_numba()
    import numba

    with warnings.catch_warnings():  # pycc is "pending deprecation", its successor unreleased (docs/design.md)
        warnings.simplefilter("ignore", PendingDeprecationWarning)
        from numba.pycc import CC
    name = name or f"kernels_{_digest()}"
    folder = _build_folder()
    if folder is None:
        raise OSError("no writable folder for the compiled kernels: " + ", ".join(map(str, _folders())))
    previous = _state.mode
    _state.mode = "record"
    for k in _KERNELS:
        k._bind()
    random_state = np.random.get_state()  # the warm-ups run as Python: NumPy's generator, not Numba's
    try:
        for module in modules():
            module.warm()
    finally:
        np.random.set_state(random_state)
        _state.mode = previous
        for k in _KERNELS:
            if previous is None:
                k._run = k._first_call
            else:
                k._bind()
    cc = CC(name)
    cc.target_cpu = "host"
    cc.verbose = False
    specs: dict[str, list[list]] = {}
    printed: dict[str, list[str]] = {}
    for k in _KERNELS:
        if k.recorded and set(k.options) - {"inline"}:
            raise ValueError(f"{k.name}: Numba options {sorted(k.options)} cannot be built ahead of time")
        for i, signature in enumerate(k.recorded):
            cc.export(f"{k.name}__{i}", signature)(k.dispatcher().py_func)
            specs.setdefault(k.name, []).append([_spec(t) for t in signature])
            printed.setdefault(k.name, []).append(str(signature))
    with tempfile.TemporaryDirectory(dir=folder) as scratch:
        cc.output_dir = scratch
        cc.compile()
        built = _extension_path(Path(scratch), name)
        (Path(scratch) / f"{name}.json").write_text(json.dumps({"numba": numba.__version__, "specs": specs,
                                                                 "signatures": printed}))  # fmt: skip
        os.replace(Path(scratch) / f"{name}.json", folder / f"{name}.json")
        os.replace(built, _extension_path(folder, name))
    # Extensions of other sources or versions: the newest few stay (other checkouts or
    # environments may share the folder), the rest go. A process that has one loaded keeps it.
    others = sorted({p.name.split(".")[0] for p in folder.glob("kernels_*.json")} - {name},
                    key=lambda n: (folder / f"{n}.json").stat().st_mtime, reverse=True)  # fmt: skip
    for stale in others[KEEP_BUILDS:]:
        for old in folder.glob(f"{stale}.*"):
            old.unlink(missing_ok=True)
    return _extension_path(folder, name)


def _spec(t: Any) -> list:
    """A Numba type as the extension's argument check reads it (no Numba needed then)."""
    from numba.core import types as nt

    if isinstance(t, nt.Array):
        return ["array", str(np.dtype(str(t.dtype))), t.ndim, t.layout, bool(t.mutable)]
    if isinstance(t, nt.BaseTuple):
        return ["tuple", [_spec(e) for e in t.types]]
    if isinstance(t, nt.Boolean):
        return ["bool"]
    if isinstance(t, nt.Integer) and t.bitwidth == 64 and t.signed:
        return ["int64"]
    if isinstance(t, nt.Float) and t.bitwidth == 64:
        return ["float64"]
    raise TypeError(f"no argument check for kernel argument type {t}")


_SCALARS = {"bool": (bool, np.bool_), "int64": (int, np.int64), "float64": (float, np.float64)}


def _accepts(signature: list[list]) -> Callable[[tuple], bool]:
    """A check that a call's arguments have exactly the types of `signature` (what Numba's
    `typeof` would say), so that the extension reads them right. It runs on every call, so it
    is written out for the signature as one expression, with no loop over the arguments, and
    compiled once."""
    scope: dict[str, Any] = {"ndarray": np.ndarray}
    n = len(signature)
    args = ", ".join(f"a{i}" for i in range(n)) + ("," if n == 1 else "")
    tests = [_test(f"a{i}", spec, scope, f"t{i}") for i, spec in enumerate(signature)]
    source = (f"def accepts(args):\n    if len(args) != {n}:\n        return False\n"
              + (f"    {args} = args\n" if n else "") + f"    return {' and '.join(tests) or 'True'}\n")  # fmt: skip
    exec(source, scope)  # noqa: S102 - the source is made here, from the build's own signatures
    return scope["accepts"]


def _test(name: str, spec: list, scope: dict[str, Any], key: str) -> str:
    """The Python expression that `name` has the type `spec` describes (constants in `scope`)."""
    kind = spec[0]
    if kind == "array":
        scope[key] = np.dtype(spec[1])
        parts = [f"type({name}) is ndarray", f"{name}.ndim == {spec[2]}",
                 f"({name}.dtype is {key} or {name}.dtype == {key})"]  # fmt: skip
        if spec[3] in ("C", "F"):
            parts.append(f"{name}.flags.{'c' if spec[3] == 'C' else 'f'}_contiguous")
        if spec[4]:
            parts.append(f"{name}.flags.writeable")
        return "(" + " and ".join(parts) + ")"
    if kind == "tuple":
        items = [_test(f"{name}[{i}]", s, scope, f"{key}_{i}") for i, s in enumerate(spec[1])]
        return f"(type({name}) is tuple and len({name}) == {len(items)}" + "".join(f" and {t}" for t in items) + ")"
    scope[key] = _SCALARS[kind]
    return f"type({name}) in {key}"


def _choose_mode() -> bool:
    """Decide how the kernels run in this process (once) and bind them; whether it compiled.
    Whatever goes wrong on the way to the extension, the JIT runs the kernels (one line says
    why, once per machine: the reason is kept in a `.failed` file beside the extension)."""
    if _state.mode is not None:
        return False
    compiled = False
    _state.mode = "jit"
    if os.environ.get(MODE_VARIABLE, "").strip().lower() != "jit" and not os.environ.get("NUMBA_DISABLE_JIT"):
        name = "kernels_unknown"
        try:
            name = f"kernels_{_digest()}"
            if _open_extension(name):
                _state.mode = "aot"
            elif _failed_marker(name) is None:
                if not can_build():
                    raise OSError(f"no C and C++ compiler or no Python headers ({_tools()})")
                with _build_lock():
                    if not _open_extension(name):  # another process may have built it meanwhile
                        build(name)
                        compiled = _open_extension(name)
                _state.mode = "aot" if _state.extension is not None else "jit"
        except Exception as exc:  # noqa: BLE001 - any failure leaves the JIT, which always works
            _state.extension, _state.specs, _state.signatures = None, {}, {}
            reason = (str(exc).strip().splitlines() or [""])[0][:300]
            folder = _build_folder()
            if folder is not None:
                try:
                    (folder / f"{name}.failed").write_text(f"{_tools()}\n{type(exc).__name__}: {exc}\n")
                except Exception:  # noqa: BLE001 - the note is a courtesy
                    pass
            print(f"wamp: the compiled kernels could not be built or loaded ({type(exc).__name__}: {reason}); "
                  "Numba's JIT runs them instead (slower start-up)", file=sys.stderr)  # fmt: skip
    for k in _KERNELS:
        k._bind()
    return compiled


class _build_lock:  # noqa: N801 - used as a context manager, like a function
    """An exclusive lock on the folder the extension is built into, where the platform has one
    (fcntl): two processes starting at once on a fresh machine build it once."""

    def __enter__(self) -> None:
        self.handle = None
        folder = _build_folder()
        try:
            import fcntl
        except ImportError:
            return
        if folder is not None:
            self.handle = open(folder / "kernels.lock", "w")  # noqa: SIM115 - held until __exit__
            fcntl.flock(self.handle, fcntl.LOCK_EX)

    def __exit__(self, *exc: object) -> None:
        if self.handle is not None:
            self.handle.close()  # releases the lock


_loaded: list[Load] = []

BLAS = "scipy.linalg.cython_blas"


def skip_blas_check() -> None:
    """In this process, import Numba's array maths (if Numba is used at all) with its BLAS check
    failing: the check imports scipy.linalg (a quarter of a second of start-up) only to offer
    np.dot and np.linalg to compiled code, and no kernel here calls them. For `wamp solve`'s own
    process, not for the Python API (whose caller's process it is)."""
    _state.skip_blas = True
    if "numba" in sys.modules:
        _import_numba()


def _import_numba() -> None:
    """Import Numba, skipping its BLAS check when `skip_blas_check()` asked. The import of
    scipy.linalg's BLAS is blocked for that moment only, so a later `import scipy.linalg` works
    as ever; Numba code of this process's own that calls np.dot would need scipy.linalg
    imported first."""
    if not _state.skip_blas or "numba.np.arraymath" in sys.modules or "scipy.linalg" in sys.modules:
        import numba  # noqa: F401

        return
    sys.modules[BLAS] = None  # makes `import scipy.linalg.cython_blas` raise ImportError
    try:
        import numba.np.arraymath  # noqa: F401
    finally:
        if BLAS in sys.modules and sys.modules[BLAS] is None:
            del sys.modules[BLAS]


def load() -> Load:
    """Make every kernel ready in this process: choose how they run (building the extension on
    the first run on a machine), then warm each module. The first call does the work and says
    what it took; later calls do nothing and return Load(0.0, False)."""
    if _loaded:
        return Load(0.0, False)
    t0 = time.perf_counter()
    built = _choose_mode()
    jit = kernels() if _state.mode == "jit" else []

    def misses() -> int:  # Numba's compiles (disk-cache misses) so far
        return sum(sum(k.dispatcher().stats.cache_misses.values()) for k in jit)

    before = misses()
    for module in modules():
        module.warm()
    compiled = built or misses() > before
    _loaded.append(Load(time.perf_counter() - t0, compiled))
    return _loaded[0]


def mode() -> str | None:
    """How the kernels run in this process: "aot", "jit", or None before the first."""
    return _state.mode
