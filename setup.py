"""The build step pyproject.toml cannot state: the example scenarios (``networks/``) and their
DEMs (``terrain/``), kept at the repository's top level, copied into the wheel as
``cosim/_examples/`` (``cosim.config.scenario.examples_root`` finds them there).  An editable
install reads them from the checkout instead.  Everything else is in pyproject.toml."""

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent


class BuildWithExamples(build_py):
    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):
            return
        target = Path(self.build_lib) / "cosim" / "_examples"
        for name in ("networks", "terrain"):
            shutil.copytree(ROOT / name, target / name, dirs_exist_ok=True,
                            ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))


setup(cmdclass={"build_py": BuildWithExamples})
