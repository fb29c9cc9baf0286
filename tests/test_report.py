"""README generation: every generated block is rewritten from the outputs, `--check` fails on a stale
one, and a README without a block the report knows (or with an unknown one) is an error."""

import pytest

from quadrotor_eap.app import report


def _readme(tmp_path, names, body="old"):
    text = (
        "# title\n\nprose 1.23 stays\n\n"
        + "\n\n".join(f"<!-- gen:{n} -->\n{body}\n<!-- /gen:{n} -->" for n in names)
        + "\n\ntail\n"
    )
    p = tmp_path / "README.md"
    p.write_text(text)
    return p


def test_blocks_are_regenerated_and_checked(tmp_path, monkeypatch):
    rendered = {n: f"generated {n} 4.56" for n in report.BLOCKS}
    monkeypatch.setattr(report, "render_blocks", lambda out, names=None: {n: rendered[n] for n in names})
    p = _readme(tmp_path, list(report.BLOCKS))
    changed = report.update_readme(p, tmp_path)
    assert sorted(changed) == sorted(report.BLOCKS)
    text = p.read_text()
    assert "prose 1.23 stays" in text and text.endswith("tail\n")
    for n in report.BLOCKS:
        assert f"<!-- gen:{n} -->\ngenerated {n} 4.56\n<!-- /gen:{n} -->" in text
    assert report.update_readme(p, tmp_path, check=True) == []  # up to date: passes
    rendered["comparison"] = "generated comparison 4.57"  # one number drifts
    with pytest.raises(report.StaleReadme, match="comparison"):
        report.update_readme(p, tmp_path, check=True)
    assert "4.57" not in p.read_text()  # --check writes nothing


def test_missing_or_unknown_blocks_are_errors(tmp_path):
    names = list(report.BLOCKS)
    with pytest.raises(ValueError, match="missing"):
        report.update_readme(_readme(tmp_path, names[1:]), tmp_path)
    with pytest.raises(ValueError, match="unknown"):
        report.update_readme(_readme(tmp_path, names + ["made-up"]), tmp_path)


def test_number_formatting():
    assert report._g(277.948) == "278" and report._g(32.045) == "32" and report._g(0.6152) == "0.615"
    assert report._g(2.0) == "2" and report._g(33.52) == "33.5"
    assert report._f(float("nan")) == "n/a" and report._f(1234.56, 1) == "1,234.6"
