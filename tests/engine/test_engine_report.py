"""README block ``engine`` (issue 16): the headline configurations with each engine architecture,
rendered from ``engine-architectures.csv``."""

from __future__ import annotations

import csv

import pytest

from quadrotor_eap.app import report

FIELDS = ("configuration", "architecture", "range_nmi", "psfc_design", "fuel_mass", "status", "reason")


def test_engine_block_renders_both_architectures(tmp_path):
    rows = [
        ("all-engine", "single-spool", 277.31, 0.61465, 1923.7, "converged", ""),
        ("all-engine", "free-turbine", 299.52, 0.61468, 1923.7, "converged", ""),
        ("peaker-electric", "single-spool", 301.2, 0.658, 1653.1, "infeasible", "engine power-limited"),
        ("peaker-electric", "free-turbine", 300.3, 0.660, 1652.7, "infeasible", "engine power-limited"),
    ]
    with (tmp_path / "engine-architectures.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(FIELDS)
        w.writerows(rows)
    text = report.render_blocks(tmp_path, ["engine"])["engine"]
    lines = text.splitlines()
    assert lines[0] == (
        "| configuration | range single-spool, nmi | range free-turbine, nmi | "
        "design PSFC single-spool | design PSFC free-turbine |"
    )
    assert lines[2] == "| all-engine | 277 | 300 | 0.615 | 0.615 |"
    assert lines[3].startswith("| peaker-electric | 301 (infeasible: engine power-limited) | 300 (infeasible")
    assert len(lines) == 4


def test_engine_block_without_the_table_says_how_to_make_it(tmp_path):
    with pytest.raises(KeyError, match="study readme"):
        report.render_blocks(tmp_path, ["engine"])
