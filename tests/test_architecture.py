"""Architecture rules of the package (STYLE.md): only the runtime imports jsbsim, so the rest
can be tested without a flight dynamics model and reused with another one."""
from __future__ import annotations

import ast
from pathlib import Path

import spinjsb

PKG = Path(spinjsb.__file__).resolve().parent


def _imports(path: Path):
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.module.split(".")[0]


def test_only_runtime_imports_jsbsim():
    users = sorted(p.name for p in PKG.glob("*.py") if "jsbsim" in set(_imports(p)))
    assert users == ["runtime.py"]


def test_every_module_declares_all():
    missing = [p.name for p in PKG.glob("*.py")
               if p.name not in ("__init__.py",) and "__all__" not in p.read_text()]
    assert not missing, missing
