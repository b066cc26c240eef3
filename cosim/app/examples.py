"""``cosim examples DIR``: the example scenarios and their DEMs copied out for a user to edit.

Copies every scenario folder of the installed examples (``config.scenario.examples_root``:
the wheel's copy, or a checkout's ``networks/``) to ``DIR/<name>/`` and the DEMs (with their
provenance) to ``DIR/terrain/``, rewriting the scenario files' ``../../terrain/`` references to
``../terrain/`` so that ``cosim run DIR/hills/scenario.toml`` runs as it is.  Written in a
temporary folder beside ``DIR`` and moved into place at the end; an existing ``DIR`` is
replaced only with ``overwrite``.
"""

from __future__ import annotations

import re
import shutil
import tempfile
from pathlib import Path

from ..config.scenario import examples_root
from ..errors import InputError

_TERRAIN = re.compile(r'^(terrain\s*=\s*")\.\./\.\./terrain/', re.M)


def copy_examples(dest: Path, overwrite: bool = False) -> list[str]:
    """Copy the examples to ``dest`` (module docstring); returns the scenario folders' names."""
    dest = Path(dest)
    root = examples_root()
    if root is None:
        raise InputError("examples", None, "the example scenarios are not installed (reinstall cosim)")
    if dest.exists() and not dest.is_dir():
        raise InputError(dest, None, "exists and is not a folder")
    if dest.exists() and any(dest.iterdir()) and not overwrite:
        raise InputError(dest, None, "exists and is not empty (use --overwrite to replace it)")
    parent = dest.absolute().parent
    if not parent.is_dir():
        raise InputError(dest, None, f"its folder {parent} does not exist")
    tmp = Path(tempfile.mkdtemp(prefix=f".{dest.name}.", dir=parent))
    names = []
    try:
        for folder in sorted(p for p in (root / "networks").iterdir() if p.is_dir() and any(p.glob("*.toml"))):
            shutil.copytree(folder, tmp / folder.name, ignore=shutil.ignore_patterns("__pycache__"))
            for toml in (tmp / folder.name).glob("*.toml"):
                toml.write_text(_TERRAIN.sub(r"\g<1>../terrain/", toml.read_text()))
            names.append(folder.name)
        shutil.copytree(root / "terrain", tmp / "terrain", ignore=shutil.ignore_patterns("__pycache__", "*.py"))
        if dest.exists():
            shutil.rmtree(dest)
        tmp.rename(dest)
        dest.chmod(0o755)  # mkdtemp made it private
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return names
