"""study uncertainty (issue 31): the Sobol' pipeline on the Ishigami function (analytic indices),
a sample set through the model inputs equals a Problem built from the sample's Config, the same
seed reproduces every number, and a killed-and-resumed run equals an uninterrupted one."""

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from quadrotor_eap.app.sensitivity import saltelli_design
from quadrotor_eap.app.uncertainty import GROSS_WEIGHT_OUTPUTS, OUTPUTS, STATEMENTS, analyze

A, B = 7.0, 0.1
ISHIGAMI = {"num_vars": 3, "names": ["x1", "x2", "x3"], "bounds": [[0.0, 1.0]] * 3}


def _ishigami_indices():
    """Analytic first-order and total indices of the Ishigami function (a = 7, b = 0.1)."""
    pi = math.pi
    v = A * A / 8 + B * pi**4 / 5 + B * B * pi**8 / 18 + 0.5
    v1, v2, v13 = 0.5 * (1 + B * pi**4 / 5) ** 2, A * A / 8, B * B * pi**8 * (1 / 18 - 1 / 50)
    return [v1 / v, v2 / v, 0.0], [(v1 + v13) / v, v2 / v, v13 / v]


def _ishigami(unit):
    x = -math.pi + 2.0 * math.pi * unit
    return np.sin(x[:, 0]) + A * np.sin(x[:, 1]) ** 2 + B * x[:, 2] ** 4 * np.sin(x[:, 0])


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_ishigami_indices_within_their_confidence_intervals(seed):
    """Measured: every error <= 0.43 of its 95 % half-width at N = 1024 (seeds 1-3)."""
    s1, st = _ishigami_indices()
    unit = saltelli_design(ISHIGAMI, 1024, seed)
    assert unit.shape == (1024 * 5, 3)
    r = analyze(ISHIGAMI, {"y": _ishigami(unit)}, seed=seed)["y"]
    for i, n in enumerate(ISHIGAMI["names"]):
        assert abs(r["S1"][n][0] - s1[i]) <= r["S1"][n][1], (n, r["S1"][n], s1[i])
        assert abs(r["ST"][n][0] - st[i]) <= r["ST"][n][1], (n, r["ST"][n], st[i])
        assert 0.0 < r["S1"][n][1] < 0.1 and 0.0 < r["ST"][n][1] < 0.1
    assert r["top3"] == ["x1", "x2", "x3"]
    assert r["blocks_used"] == 1024 and r["blocks_dropped"] == 0


def test_a_failed_evaluation_drops_its_block_and_is_counted():
    s1, st = _ishigami_indices()
    unit = saltelli_design(ISHIGAMI, 1024, 1)
    y = _ishigami(unit)
    y[7] = np.nan  # block 1 (rows 5-9)
    y[5 * 100 + 4] = np.nan  # block 100, its B row
    r = analyze(ISHIGAMI, {"y": y}, statements=["y"], seed=1)["y"]
    assert r["blocks_used"] == 1022 and r["blocks_dropped"] == 2
    for i, n in enumerate(ISHIGAMI["names"]):
        assert abs(r["ST"][n][0] - st[i]) <= r["ST"][n][1]
    # the distribution uses the finite A and B rows only: 2 x 1024 - 1
    d = r["distribution"]
    assert d["n"] == 2047
    assert r["probability"] == d["n_positive"] / d["n"]
    lo, hi = r["probability_ci"]
    assert lo < r["probability"] < hi and hi - lo < 0.05


def test_outputs_are_data_ranges_then_statements():
    names = [o.name for o in OUTPUTS]
    assert len(names) == len(set(names)) == 6 + len(STATEMENTS)
    assert {o.sizing for o in OUTPUTS} == {"fixed-powertrain-weight"}
    assert {(o.sizing, o.column) for o in GROSS_WEIGHT_OUTPUTS} == {("closed", "gross_weight_lbm")}
    assert len(GROSS_WEIGHT_OUTPUTS) == 6
    o = next(o for o in OUTPUTS if o.name == "all-engine_over_peaker-electric")
    ok = {"converged": True, "range_nmi": 280.0}
    assert o.value({"all-engine": ok, "peaker-electric": {**ok, "range_nmi": 270.0}}) == 10.0
    assert math.isnan(o.value({"all-engine": ok, "peaker-electric": {**ok, "converged": False}}))


@pytest.mark.slow
def test_a_sample_set_on_the_inputs_equals_a_problem_of_its_config():
    """Every declared key at once, at a point off every default: the designs of the one Problem with
    the sample written into its inputs (the study's way) equal those of a Problem built from the
    sample's Config (asserted 1e-9 relative; both converge to 1e-10 absolute residuals)."""
    from quadrotor_eap.app.runner import QuadrotorModel
    from quadrotor_eap.app.uncertain import load_uncertainty
    from quadrotor_eap.app.uncertainty import config_inputs, uncertainty_cases
    from quadrotor_eap.config import Config

    unc = load_uncertainty()
    values = unc.scale(np.full((1, len(unc.keys)), 0.8))
    cfg = Config()
    configurations = ("all-engine", "peaker-electric", "backup-electric")
    cases = uncertainty_cases(unc, values, cfg, config_inputs(unc, cfg), configurations)
    base, own = QuadrotorModel(cfg), QuadrotorModel(unc.config(cfg, values[0]))
    for case in cases:
        r1 = base.run(case.arch, inputs=dict(case.extra), cold=True)
        r2 = own.run(case.arch.name if case.arch.hybridization is None else case.arch.hybridization, cold=True)
        assert r1.converged and r2.converged, (r1.reason, r2.reason)
        for k in ("range_nmi", "weight_battery_lbm", "weight_fuel_lbm", "weight_hardware_lbm", "c_rate_max"):
            assert getattr(r1, k) == pytest.approx(getattr(r2, k), rel=1e-9, abs=1e-9), (case.label, k)
    # and the sample moved the designs: not the default's numbers
    assert base.run("all-engine", cold=True).range_nmi != pytest.approx(
        base.run(cases[0].arch, inputs=dict(cases[0].extra), cold=True).range_nmi, rel=1e-3
    )


@pytest.mark.slow
def test_warm_started_rows_equal_their_cold_solves(tmp_path):
    """The AB rows of a block start from its A row's state (one row per configuration): the same
    designs as cold starts to WARM_RTOL, in fewer Newton iterations; A and B rows start cold."""
    from quadrotor_eap.app.designs import sweep_designs
    from quadrotor_eap.app.uncertain import load_uncertainty
    from quadrotor_eap.app.uncertainty import SEED, WARM_RTOL, config_inputs, sweep_group, uncertainty_cases
    from quadrotor_eap.config import Config

    toml = tmp_path / "tiny.toml"
    toml.write_text(TINY)
    unc, cfg = load_uncertainty(toml), Config()
    values = unc.scale(saltelli_design(unc.problem(), 2, SEED))[:4]  # one block: A, AB_1, AB_2, B
    confs = ("all-electric", "peaker-electric")
    rows = {}
    for warm in (False, True):
        cases = uncertainty_cases(unc, values, cfg, config_inputs(unc, cfg), confs, warm_start=warm)
        assert [c.warm_from for c in cases] == ([None] * 2 + [0, 1, 0, 1] + [None] * 2 if warm else [None] * 8)
        rows[warm] = sweep_designs(cases, tmp_path / str(warm), "u", cfg, False, cold=True, group=sweep_group(2, 2))
    assert sweep_group(2, 2) == 8
    for a, b in zip(rows[False], rows[True]):
        assert a["converged"] and b["converged"] and b["attempts"] == 1
        for k in ("range_nmi", "weight_battery_lbm", "weight_fuel_lbm"):
            assert abs(a[k] - b[k]) <= WARM_RTOL * max(1.0, abs(a[k])), (a["label"], k)
    its = {w: [r["newton_iterations"] for r in rows[w]] for w in rows}
    assert its[True][:2] == its[False][:2] and its[True][-2:] == its[False][-2:]
    assert sum(its[True][2:6]) < sum(its[False][2:6])


@pytest.mark.slow
def test_a_closed_sample_set_on_the_inputs_equals_a_problem_of_its_config():
    """Closed sizing (the gross-weight outputs): the powers reach the model through the vehicle's
    calibrated parameters (``quadrotor_eap.system.derived_inputs``), set per sample from its Config;
    the closed gross weight of the one Problem equals that of a Problem built from the sample's
    closed Config (1e-9 relative; the closure converges to 1e-10), and the sample moved it."""
    from quadrotor_eap.app.runner import QuadrotorModel
    from quadrotor_eap.app.uncertain import load_uncertainty
    from quadrotor_eap.app.uncertainty import config_inputs, uncertainty_cases
    from quadrotor_eap.vehicle.vehicle import closed_config

    unc = load_uncertainty()
    values = unc.scale(np.full((1, len(unc.keys)), 0.8))
    cfg = closed_config()
    binding = config_inputs(unc, cfg)
    assert "vehicle.lift_to_drag" not in {pn for hits in binding.values() for pn in hits}
    cases = uncertainty_cases(unc, values, cfg, binding, ("all-engine", "backup-electric"))
    assert any(pn == "vehicle.lift_to_drag" for pn, _v in cases[0].extra)
    base, own = QuadrotorModel(cfg), QuadrotorModel(unc.config(cfg, values[0]))
    for case in cases:
        r1 = base.run(case.arch, inputs=dict(case.extra), cold=True)
        r2 = own.run(case.arch.name, cold=True)
        assert r1.converged and r2.converged, (r1.reason, r2.reason)
        for k in ("gross_weight_lbm", "range_nmi", "weight_battery_lbm", "weight_fuel_lbm"):
            assert getattr(r1, k) == pytest.approx(getattr(r2, k), rel=1e-9, abs=1e-9), (case.label, k)
        assert r1.gross_weight_lbm != pytest.approx(base.run(case.arch, cold=True).gross_weight_lbm, rel=1e-4)


# ---- the study end to end: a tiny declaration, N = 2, the CLI ------------------------------------
TINY = """
[[assumption]]
key = "electrical.battery_specific_energy"
distribution = "uniform"
low = 300.0
high = 500.0
rationale = "test"
source = "test"
judgement = "test"

[[assumption]]
key = "engine.turbine_efficiency"
distribution = "triangular"
low = 0.82
mode = 0.85
high = 0.88
rationale = "test"
source = "test"
judgement = "test"
"""
N_DESIGNS = 2 * (2 + 2) * 6


def _launch(out, toml, *extra):
    env = dict(os.environ, OPENMDAO_REPORTS="0", PYTHONWARNINGS="ignore")
    argv = ["study", "uncertainty", "--out", str(out), "--uncertainty", str(toml), "--base-samples", "2", *extra]
    return subprocess.Popen(
        [sys.executable, "-m", "quadrotor_eap", *argv],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )


def _summary(out):
    s = json.loads((Path(out) / "uncertainty-summary.json").read_text())
    s.pop("wall_time_s")  # wall-clock time: the work a run took, not a result
    s["runs"].pop("solve_time_sum_s")
    return s


#: two runs of the same design: a rerun in a new process repeats every operation (measured: equal);
#: a resumed run or another MPI rank solves a design after other designs (the memo of cold solves
#: differs), which moves the designs by round-off, and the Sobol' estimates of a range *difference*
#: from two blocks amplify it (measured 1.4e-12 relative under mpiexec -n 2): asserted 1e-9
RTOL_RERUN, RTOL_OTHER_ORDER = 1e-12, 1e-9


def _close(a, b, path="", rtol=RTOL_RERUN):
    """Every number equal to ``rtol`` (each case starts cold), strings equal."""
    if isinstance(a, dict):
        assert a.keys() == b.keys(), path
        for k in a:
            _close(a[k], b[k], f"{path}.{k}", rtol)
    elif isinstance(a, list):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            _close(x, y, f"{path}[{i}]", rtol)
    elif isinstance(a, float) and isinstance(b, float):
        assert (math.isnan(a) and math.isnan(b)) or a == pytest.approx(b, rel=rtol, abs=rtol), path
    else:
        assert a == b, path


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    d = tmp_path_factory.mktemp("uncertainty")
    toml = d / "tiny.toml"
    toml.write_text(TINY)
    proc = _launch(d / "reference", toml, "--quiet")
    _o, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, err
    return d, toml


@pytest.mark.slow
def test_the_study_writes_its_outputs_and_the_same_seed_reproduces_them(tiny, tmp_path):
    d, toml = tiny
    ref = d / "reference"
    for f in ("uncertainty.csv", "uncertainty.db", "uncertainty-samples.csv", "uncertainty-summary.md"):
        assert (ref / f).is_file(), f
    assert (ref / "fig_uncertainty_range.png").is_file()
    s = _summary(ref)
    assert s["design"]["samples"] == 8 and s["runs"]["n_designs"] == N_DESIGNS
    assert s["runs"]["n_failed"] == len(s["runs"]["failed_cases"])
    for name, o in s["outputs"].items():
        assert (ref / f"fig_uncertainty_sobol_{name}.png").is_file()
        assert set(o["ST"]) == {"electrical.battery_specific_energy", "engine.turbine_efficiency"}
    # the all-electric range does not depend on the engine (an index of round-off; measured <= 1.3e-25),
    # the all-engine range not on the battery
    ae = s["outputs"]["range_all-electric"]["ST"]
    assert ae["electrical.battery_specific_energy"][0] > 0.1 and abs(ae["engine.turbine_efficiency"][0]) < 1e-12
    ag = s["outputs"]["range_all-engine"]["ST"]
    assert ag["engine.turbine_efficiency"][0] > 0.1 and abs(ag["electrical.battery_specific_energy"][0]) < 1e-12
    proc = _launch(tmp_path / "again", toml, "--quiet")
    _o, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, err
    _close(_summary(ref), _summary(tmp_path / "again"))
    assert (ref / "uncertainty-samples.csv").read_text() == (tmp_path / "again" / "uncertainty-samples.csv").read_text()
    # another seed: another sample
    proc = _launch(tmp_path / "other", toml, "--quiet", "--seed", "7")
    _o, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, err
    assert _summary(tmp_path / "other")["outputs"] != _summary(ref)["outputs"]


@pytest.mark.slow
def test_killed_then_resumed_equals_an_uninterrupted_run(tiny, tmp_path):
    d, toml = tiny
    out = tmp_path / "run"
    proc = _launch(out, toml, "--quiet")
    part = out / "uncertainty.part.csv"
    t0 = time.monotonic()
    while not (part.is_file() and part.read_text().count("\n") >= 1 + 10):
        assert proc.poll() is None, proc.stderr.read()
        assert time.monotonic() - t0 < 240, "no rows appeared"
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.communicate(timeout=60)
    assert not (out / "uncertainty-summary.json").exists()
    n_done = part.read_text().count("\n") - 1
    assert 10 <= n_done < N_DESIGNS
    proc = _launch(out, toml, "--resume")
    _o, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, err
    ran = [ln for ln in err.splitlines() if ln.startswith("uncertainty: case ")]
    assert len(ran) == N_DESIGNS - n_done
    _close(_summary(d / "reference"), _summary(out), rtol=RTOL_OTHER_ORDER)


@pytest.mark.parametrize(
    "extra, words",
    [
        (["--base-samples", "3"], r"base sample count must be a power of two >= 2, got 3"),
        (["--seed", "-1"], r"the seed must be an integer >= 0, got -1"),
        (["--uncertainty", "none.toml"], r"none\.toml: uncertainty file not found"),
        (
            ["--uncertainty", "bad.toml"],
            r"bad\.toml: assumption 1 \(engine\.fuel_lhv\): high = -2 is not a valid value",
        ),
    ],
)
def test_bad_input_is_one_line_and_exit_2_before_any_work(tmp_path, capsys, extra, words):
    import re

    from quadrotor_eap.app.cli import main

    (tmp_path / "bad.toml").write_text(
        TINY.replace("electrical.battery_specific_energy", "engine.fuel_lhv").replace("500.0", "-2")
    )
    code = main(["study", "uncertainty", "--out", str(tmp_path / "o"), "--quiet", *extra])
    err = capsys.readouterr().err
    assert code == 2 and len(err.strip().splitlines()) == 1 and re.search(words, err), err
    assert not list((tmp_path / "o").glob("uncertainty*"))


def test_study_options_belong_to_their_study(tmp_path, capsys):
    from quadrotor_eap.app.cli import main

    assert main(["study", "grid", "--seed", "3", "--out", str(tmp_path)]) == 2
    assert "study grid: no option --seed (it takes none)" in capsys.readouterr().err


def _fake_summary(st=0.5, half=0.05, median=100.0, p=0.9, n=2048, blocks=64):
    idx = {"a": (st, half), "b": (0.0, 0.01)}
    dist = {
        "n": n,
        "median": median,
        "p5": median - 10,
        "p95": median + 10,
        "p_positive": p,
        "n_positive": round(p * n),
    }
    out = {"label": "range x - y", "units": "nmi", "statement": True, "S1": idx, "ST": idx, "top3": ["a", "b"]}
    out["blocks_used"] = blocks
    out.update(distribution=dist, probability=p, probability_ci=(p - 0.01, p + 0.01))
    return {
        "design": {
            "base_samples": 4,
            "samples": 16,
            "assumptions": 2,
            "configurations": ["x", "y"],
            "seed": 1,
            "num_resamples": 100,
            "conf_level": 0.95,
        },
        "runs": {"n_designs": 32, "n_failed": 0, "solve_time_sum_s": 60.0},
        "uncertainty": {"assumptions": [{"key": "a", "text": "uniform 1-2"}, {"key": "b", "text": "uniform 3-4"}]},
        "outputs": {"x_over_y": out},
    }


def test_agreement_within_confidence_intervals_and_its_failures():
    from quadrotor_eap.app.uncertainty import agreement
    from quadrotor_eap.app.uncertainty.analysis import _wilson

    # Wilson score interval, 8 of 10 at 95 %: 0.4902-0.9433 (Agresti & Coull 1998, their formula)
    assert _wilson(8, 10) == pytest.approx((0.4902, 0.9433), abs=1e-4)

    committed = _fake_summary()
    a = agreement(_fake_summary(st=0.58, half=0.1, n=8, p=7 / 8), committed)
    assert a["agrees"] and a["checked"] == 4 + 1 + 1  # 2 x 2 indices, the median, the probability
    bad = agreement(_fake_summary(st=0.7, half=0.1, median=130.0, p=0.125, n=8), committed)
    assert not bad["agrees"] and len(bad["disagreements"]) == 4  # S1 a, ST a, the median, P
    assert any("committed median 100.00 outside 120.00-140.00" in d for d in bad["disagreements"])
    # a few blocks: no bootstrap interval to compare; the shared samples are compared instead
    few = _fake_summary(st=0.9, half=0.01, n=8, p=7 / 8, blocks=4)
    rows = [{"sample": 0, "x_over_y": 10.0}, {"sample": 1, "x_over_y": float("nan")}]
    a = agreement(
        few, committed, rows, [{"sample": 0, "x_over_y": 10.0 + 1e-9}, {"sample": 1, "x_over_y": float("nan")}]
    )
    assert a["agrees"] and a["checked"] == 1 + 1 + 1 and a["shared_samples"] == 2
    assert a["sample_deviation_max"] == pytest.approx(1e-10, rel=1e-3)
    a = agreement(few, committed, rows, [{"sample": 0, "x_over_y": 10.001}, {"sample": 1, "x_over_y": 3.0}])
    assert not a["agrees"] and len(a["disagreements"]) == 2


def test_the_sample_deviation_prints_as_its_decade():
    from quadrotor_eap.app.uncertainty.readme import deviation_text

    assert deviation_text(0.0) == "0"
    assert deviation_text(1.9e-11) == deviation_text(9.9e-11) == "< 1e-10"
    assert deviation_text(1e-10) == "< 1e-9"


def test_the_readme_block_renders_the_committed_run_and_the_check():
    from quadrotor_eap.app import report
    from quadrotor_eap.app.uncertainty import agreement, uncertainty_block

    c = _fake_summary()
    text = uncertainty_block(c, agreement(c, c))
    assert "| `a` | uniform 1-2 |" in text
    assert "x flies further than y: P = 0.90, is uncertain; decided by `a`, `b`." in text
    assert "agrees with the committed run (6 checks" in text
    assert "uncertainty" in report.BLOCKS


@pytest.mark.parametrize(
    "key, lo, hi, words",
    [
        ("rotor.radius", 12.0, 14.0, r"rotor\.radius reaches the model input rotor\.disk_area transformed"),
        # only the full TMS accounting builds the coolant lines: under the paper's accounting no input carries it
        ("tms.coolant_line_length", 10.0, 20.0, r"tms\.coolant_line_length is read only when the model is set up"),
    ],
)
def test_a_key_the_problem_cannot_take_per_sample_is_refused(key, lo, hi, words):
    from quadrotor_eap.app.uncertain import Distribution, Uncertainty
    from quadrotor_eap.app.uncertainty import config_inputs
    from quadrotor_eap.config import Config, ConfigError

    cfg = Config()
    d = Distribution(key, "uniform", lo, hi, None, cfg.units(key), "r", "s", "")
    with pytest.raises(ConfigError, match=words):
        config_inputs(Uncertainty((d,), "test"), cfg)


@pytest.mark.slow
def test_under_mpiexec_the_study_equals_the_serial_run(tiny, tmp_path):
    """Two ranks, each a sample's six designs on one rank: the summary equals the serial one (1e-12)."""
    import shutil

    pytest.importorskip("mpi4py")
    mpiexec = shutil.which("mpiexec", path=os.path.dirname(sys.executable) + os.pathsep + os.environ.get("PATH", ""))
    if mpiexec is None:
        pytest.skip("mpiexec not found")
    d, toml = tiny
    argv = ["study", "uncertainty", "--out", str(tmp_path / "p"), "--uncertainty", str(toml), "--base-samples", "2"]
    r = subprocess.run(
        [mpiexec, "-n", "2", sys.executable, "-m", "quadrotor_eap", *argv, "--quiet"],
        capture_output=True,
        text=True,
        timeout=300,
        env=dict(os.environ, OPENMDAO_REPORTS="0"),
    )
    assert r.returncode == 0, r.stderr
    assert "on 2 MPI ranks" in r.stdout
    _close(_summary(d / "reference"), _summary(tmp_path / "p"), rtol=RTOL_OTHER_ORDER)
