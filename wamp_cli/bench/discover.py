"""Which files a bench solves, in what order, and in which group (see the package doc)."""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

from ..errors import InputError

INSTANCE_SUFFIXES = (".yaml", ".yml", ".json")


def natural_key(text: str) -> tuple:
    """Sort key putting digit runs in numeric order: 'wp9' < 'wp10'."""
    parts = re.split(r"(\d+)", text)
    return (tuple(int(p) if i % 2 else p.lower() for i, p in enumerate(parts)), text)


def is_plan_file(path: Path) -> bool:
    name = path.name.lower()
    if name.endswith(".plan.json"):
        return True
    if path.suffix.lower() != ".json":
        return False
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError, RecursionError):
        return False  # unreadable: kept, so that the bench reports it
    return isinstance(data, dict) and "format" in data


def collect_instances(folder: str | Path) -> list[Path]:
    """Instance files in `folder` and its subfolders, plan files skipped, in natural order."""
    root = Path(folder)
    if not root.exists():
        raise InputError(f"{root}: no such folder")
    if not root.is_dir():
        raise InputError(f"{root}: not a folder")
    found: list[Path] = []
    for dirpath, dirnames, filenames in os.walk(root, followlinks=False):
        dirnames[:] = [d for d in dirnames if not d.startswith(".") and d != "__pycache__"]
        for name in filenames:
            if name.startswith("."):
                continue
            path = Path(dirpath) / name
            if path.suffix.lower() in INSTANCE_SUFFIXES and not is_plan_file(path):
                found.append(path)
    return sorted(found, key=lambda p: natural_key(relative(p, root)))


def relative(path: Path, root: Path) -> str:
    try:
        return path.relative_to(root).as_posix()
    except ValueError:
        return path.name


SEED_SUFFIX = re.compile(r"[-_]s(?:eed)?\d+$")


def group_of(path: str | Path, root: str | Path) -> str:
    """The group of an instance: its subfolder relative to `root`, else its name less `-s<N>`."""
    path, root = Path(path), Path(root)
    try:
        rel = path.relative_to(root)
    except ValueError:
        rel = Path(path.name)
    if rel.parent != Path("."):
        return rel.parent.as_posix()
    stem = rel.name
    for suffix in INSTANCE_SUFFIXES:
        if stem.lower().endswith(suffix):
            stem = stem[: -len(suffix)]
            break
    return SEED_SUFFIX.sub("", stem) or stem


def family_of(group: str) -> str:
    """Groups that differ only in their numbers form a family: 'wp10-v4' -> 'wp*-v*'."""
    return re.sub(r"\d+(?:\.\d+)?", "*", group)
