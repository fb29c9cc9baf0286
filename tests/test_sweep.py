"""SweepDriver: failed cases are recorded as failed (CSV and SQLite), others unaffected; resume."""
import csv

import numpy as np
import openmdao.api as om
import pytest

from quadrotor_eap.sweep import Column, read_cases, run_sweep


class SqrtComp(om.ExplicitComponent):
    """y = sqrt(x); x < 0 is an AnalysisError (a case that cannot be solved)."""

    def setup(self):
        self.add_input("x", 1.0)
        self.add_output("y", 1.0)
        self.declare_partials("y", "x")

    def compute(self, inputs, outputs):
        if inputs["x"][0] < 0:
            raise om.AnalysisError(f"{self.pathname}: x = {inputs['x'][0]:g} < 0")
        outputs["y"] = np.sqrt(inputs["x"])

    def compute_partials(self, inputs, J):
        J["y", "x"] = 0.5 / np.sqrt(inputs["x"])


def _problem():
    p = om.Problem(reports=False)
    p.model.add_subsystem("c", SqrtComp(), promotes=["*"])
    return p


def _nan_check(prob):
    y = prob.get_val("y")
    return (bool(np.all(np.isfinite(y))), "" if np.all(np.isfinite(y)) else "NaN in y")


def test_failed_case_is_recorded_as_failed(tmp_path):
    xs = [4.0, -1.0, 9.0]
    res = run_sweep(_problem(), [{"x": x} for x in xs], [{"label": f"x={x}"} for x in xs],
                    [Column("y", "y")], tmp_path / "s.csv", tmp_path / "s.db", progress=False)
    assert res.n_failed == 1
    rows = list(csv.DictReader((tmp_path / "s.csv").open()))
    assert [r["converged"] for r in rows] == ["True", "False", "True"]
    assert float(rows[0]["y"]) == pytest.approx(2.0) and float(rows[2]["y"]) == pytest.approx(3.0)
    assert rows[1]["y"] == ""  # never the previous case's 2.0
    assert "x = -1 < 0" in rows[1]["reason"]
    cases = read_cases(tmp_path / "s.db")
    assert [c["success"] for c in cases] == [True, False, True]
    assert "x = -1 < 0" in cases[1]["msg"]


def test_post_solve_check_marks_failure(tmp_path):
    def check(prob):
        return (prob.get_val("y")[0] < 2.5, "y above 2.5")
    res = run_sweep(_problem(), [{"x": 4.0}, {"x": 9.0}], [{}, {}], [Column("y", "y")],
                    tmp_path / "c.csv", check=check, progress=False)
    assert [r["converged"] for r in res.rows] == [True, False]
    assert res.rows[1]["reason"] == "y above 2.5"


def test_resume_runs_only_missing_cases(tmp_path):
    cases = [{"x": float(x)} for x in (1, 4, 9, 16)]
    labels = [{} for _ in cases]
    run_sweep(_problem(), cases[:2], labels[:2], [Column("y", "y")], tmp_path / "r.csv", progress=False)
    seen = []
    res = run_sweep(_problem(), cases, labels, [Column("y", "y")], tmp_path / "r.csv", resume=True,
                    before_case=lambda prob, i: seen.append(i), progress=False)
    assert seen == [2, 3]
    assert [r["y"] for r in res.rows] == pytest.approx([1.0, 2.0, 3.0, 4.0])
    rows = list(csv.DictReader((tmp_path / "r.csv").open()))
    assert [int(r["case"]) for r in rows] == [0, 1, 2, 3]
