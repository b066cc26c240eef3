"""Where the committed scenarios are: the repository's ``networks/`` folder.

Found beside the package in a source checkout (an editable install), else in the
current directory (a non-editable ``pip install .`` run from the checkout).
"""

from __future__ import annotations

from pathlib import Path

from ..errors import InputError


def scenarios_dir() -> Path:
    """The ``networks/`` folder of the committed scenarios (InputError when none is found)."""
    for root in (Path(__file__).resolve().parents[2], Path.cwd()):
        if (root / "networks" / "hills" / "scenario.toml").is_file():
            return root / "networks"
    raise InputError("networks", None, "the committed scenarios are not here: run from the repository's "
                     "root, or name a scenario file")


def default_scenario() -> Path:
    """``networks/hills/scenario.toml``."""
    return scenarios_dir() / "hills" / "scenario.toml"
