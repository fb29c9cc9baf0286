"""Shared test set-up: no OpenMDAO automatic reports, outputs kept in a temporary folder."""

import os

os.environ["OPENMDAO_REPORTS"] = "0"
os.environ.setdefault("OPENMDAO_WORKDIR", os.path.join(os.path.dirname(__file__), "..", ".om_out"))

import pytest  # noqa: E402


@pytest.fixture(autouse=True)
def _run_in_tmp(tmp_path, monkeypatch):
    """Every test runs in its own temporary folder, so *_out/ folders never land in the repo."""
    monkeypatch.chdir(tmp_path)
    yield
