"""Packaging: pyproject lists every sub-package, and the installed package finds maps/."""
import tomllib
from pathlib import Path

import quadrotor_eap

ROOT = Path(__file__).resolve().parents[1]


def test_pyproject_lists_every_subpackage():
    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    found = {"quadrotor_eap." + ".".join(p.parent.relative_to(ROOT / "quadrotor_eap").parts)
             for p in (ROOT / "quadrotor_eap").rglob("__init__.py")}
    found = {f.rstrip(".") for f in found} | {"quadrotor_eap", "quadrotor_eap.maps"}
    assert found <= listed, f"add to pyproject.toml packages: {sorted(found - listed)}"


def test_maps_are_found():
    assert quadrotor_eap.maps_path("__init__.py").is_file()
