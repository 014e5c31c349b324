"""Where the package's JSBSim data live (aircraft and run scripts).

In a source tree or an editable install the folders ``aircraft/`` and ``scripts_xml/`` sit at
the top of the repository, beside ``spinjsb/``.  A wheel carries the same folders inside the
package as ``spinjsb/data/aircraft`` and ``spinjsb/data/scripts_xml``.  The environment variable
``SPINJSB_ROOT`` (a folder holding ``aircraft/`` and ``scripts_xml/``) overrides both.
"""
from __future__ import annotations

import os
from pathlib import Path

from .errors import InputError

__all__ = ["DEFAULT_AIRCRAFT", "aircraft_dir", "scripts_dir", "aircraft_file", "bundled_aero_data"]

DEFAULT_AIRCRAFT = "lowwing_t4"
_PKG = Path(__file__).resolve().parent


def _root_candidates():
    env = os.environ.get("SPINJSB_ROOT")
    if env:
        yield Path(env)
    yield _PKG.parent          # source tree / editable install
    yield _PKG / "data"        # wheel


def _find(sub: str) -> Path:
    # the root is the first candidate that holds the bundled aircraft
    for root in _root_candidates():
        if (root / "aircraft" / DEFAULT_AIRCRAFT).is_dir():
            d = root / sub
            if d.is_dir():
                return d
            break
    raise InputError(f"spinjsb: cannot find the {sub!r} folder (looked beside and inside {_PKG})")


def aircraft_dir() -> Path:
    """Folder holding ``NAME/NAME.xml`` aircraft (JSBSim's aircraft path)."""
    return _find("aircraft")


def scripts_dir() -> Path:
    """Folder holding the package's JSBSim run scripts."""
    return _find("scripts_xml")


def aircraft_file(name: str = DEFAULT_AIRCRAFT) -> Path:
    """Path of ``aircraft/NAME/NAME.xml``."""
    return aircraft_dir() / name / f"{name}.xml"


def bundled_aero_data(name: str = DEFAULT_AIRCRAFT) -> Path:
    """Path of the bundled (geometry-estimated) aerodynamic data base of an aircraft."""
    return aircraft_dir() / name / "aero" / "aero_database.xml"
