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


def test_version_flag_and_license_match_the_project_metadata(capsys):
    import tomllib
    from pathlib import Path

    from quadrotor_eap import __version__
    from quadrotor_eap.cli import main
    root = Path(__file__).resolve().parents[1]
    meta = tomllib.loads((root / "pyproject.toml").read_text())["project"]
    assert __version__ == meta["version"]
    try:
        main(["--version"])
    except SystemExit as exc:
        assert exc.code == 0
    assert capsys.readouterr().out.strip() == f"quadrotor-eap {meta['version']}"
    assert meta["license"]["text"] == "Apache-2.0"
    assert "Apache License" in (root / "LICENSE").read_text() and "Version 2.0" in (root / "LICENSE").read_text()
