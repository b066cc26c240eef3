"""Typed TOML tables with one-line errors, shared by scenario and sweep files.

Every error is an ``InputError`` naming the file, the key and the rule.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path
from typing import Any, Callable

from ..errors import InputError

_REQUIRED = object()


class Table:
    """Typed access to one TOML table that remembers which keys were read."""

    def __init__(self, source: Path, prefix: str, data: Any) -> None:
        if not isinstance(data, dict):
            raise InputError(source, prefix, "must be a table")
        self.source, self.prefix, self.data, self.seen = source, prefix, data, set()

    def key(self, name: str) -> str:
        return f"{self.prefix}.{name}" if self.prefix else name

    def get(self, name: str, kind: type, default: Any = _REQUIRED,
            check: Callable[[Any], bool] | None = None, rule: str = "") -> Any:
        self.seen.add(name)
        if name not in self.data:
            if default is _REQUIRED:
                raise InputError(self.source, self.key(name), "is required")
            return default
        value = self.data[name]
        if kind is float and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
            raise InputError(self.source, self.key(name),
                             f"must be {_KIND_NAMES[kind]}, got {type(value).__name__} {value!r}")
        if kind is float and not math.isfinite(value):
            raise InputError(self.source, self.key(name), "must be a finite number")
        if check is not None and not check(value):
            raise InputError(self.source, self.key(name), f"{rule}, got {value!r}")
        return value

    def table(self, name: str, required: bool = True) -> "Table":
        self.seen.add(name)
        if name not in self.data:
            if required:
                raise InputError(self.source, self.key(name), "table is required")
            return Table(self.source, self.key(name), {})
        return Table(self.source, self.key(name), self.data[name])

    def file(self, name: str) -> Path:
        path = (self.source.parent / self.get(name, str)).resolve()
        if not path.is_file():
            raise InputError(self.source, self.key(name), f"file {path} does not exist")
        return path

    def done(self) -> None:
        unknown = sorted(set(self.data) - self.seen)
        if unknown:
            raise InputError(self.source, self.key(unknown[0]), "unknown key")


_KIND_NAMES = {float: "a number", int: "an integer", str: "a string", list: "an array", dict: "a table"}
positive = (lambda v: v > 0, "must be > 0")
non_negative = (lambda v: v >= 0, "must be >= 0")
at_least_one = (lambda v: v >= 1, "must be >= 1")


def read_toml(path: str | Path, what: str) -> tuple[Path, dict]:
    """A TOML file's tables; one-line InputErrors for a missing, undecodable or invalid file
    (``what``: "scenario", "sweep", for the message)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(path, None, f"{what} file does not exist")
    try:
        return path, tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise InputError(path, None, f"not valid TOML ({exc})") from None
    except UnicodeDecodeError:
        raise InputError(path, None, "not a UTF-8 text file") from None


def whole_multiple(value: float, unit: float) -> bool:
    """``value`` is a whole multiple of ``unit`` (to 1e-9 relative): the rule for the
    planner period h against the SUMO step."""
    ratio = value / unit
    return abs(ratio - round(ratio)) <= 1e-9
