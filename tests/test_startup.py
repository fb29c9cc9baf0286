"""The `quadrotor-eap design` start-up (issue 18): the study records, the map reader's comment stripping
(a regular expression since issue 18; the same text, blanks and errors as before), the garbage
collector setting and the process entry point. What the command imports is measured by
``benchmarks/design_imports.py``, not asserted here."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from quadrotor_eap.npss_map import MapSyntaxError, parse_map


def test_every_study_record_names_functions_that_exist():
    from quadrotor_eap.app.studies import STUDIES
    from quadrotor_eap.app.study_index import STUDY_HELP

    assert list(STUDIES) == list(STUDY_HELP)
    for name, st in STUDIES.items():
        assert callable(st.runner()) and st.help == STUDY_HELP[name], name
        assert st.plot is None or callable(st.plotter()), name


def test_comments_are_skipped_and_line_numbers_kept():
    text = (
        "// a line comment\n"
        "Subelement Kind nm { /* a block\n"
        "comment over two lines */ a = 1.5; // trailing\n"
        "b = 2 /**/ ; c/* inside */= 3;\n"
        "}\n"
    )
    m = parse_map(text, "s")
    assert (m.kind, m.name, m.scalars) == ("Kind", "nm", {"a": 1.5, "b": 2.0, "c": 3.0})
    with pytest.raises(MapSyntaxError, match=r"^s:4: "):  # the line count survives the comments
        parse_map(text.replace("c/* inside */= 3", "c = ="), "s")


def test_an_unclosed_block_comment_names_its_line():
    with pytest.raises(MapSyntaxError, match=r"^s:3: unterminated /\* comment"):
        parse_map("Subelement K n {\n a = 1;\n /* b\n }", "s")


def test_main_gives_the_caller_its_garbage_collector_setting_back(capsys):
    """main() pauses the cyclic collector for `design` only, and restores the caller's setting."""
    import gc

    from quadrotor_eap.app.cli import main

    assert gc.isenabled()
    assert main(["config"]) == 0 and gc.isenabled()
    assert main(["design", "--hybridization", "7"]) == 2 and gc.isenabled()  # bad input
    gc.disable()
    try:
        assert main(["config"]) == 0 and not gc.isenabled()
    finally:
        gc.enable()
    capsys.readouterr()


def test_the_process_entry_point_exits_with_the_code_and_writes_the_json(tmp_path):
    """``python -m quadrotor_eap`` (cli.run): the design's exit code, its complete JSON file (the
    objects frozen before exit lose nothing), and a bad flag's code 2."""
    import json

    env = {k: v for k, v in os.environ.items() if k not in ("MPLBACKEND", "OPENMDAO_REPORTS")}
    out = tmp_path / "r.json"
    r = subprocess.run(
        [sys.executable, "-m", "quadrotor_eap", "design", "--json", str(out)],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
        cwd=tmp_path,
    )
    assert r.returncode == 0, r.stderr
    # no OpenMDAO automatic reports or output folders (``<name>_out/reports``): every Problem reports=False
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.json"]
    data = json.loads(out.read_text())
    assert data["converged"] is True and data["range_nmi"] > 0.0
    assert f"wrote {out}" in r.stdout
    bad = subprocess.run(
        [sys.executable, "-m", "quadrotor_eap", "design", "--power-scale", "x"],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )
    assert bad.returncode == 2 and "power scale" in bad.stderr
