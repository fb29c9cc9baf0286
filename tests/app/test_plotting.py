"""app.plotting: every PNG is saved by one function, at one resolution, into a folder it creates."""

from __future__ import annotations

import subprocess
import sys

import matplotlib.image as mpimg

from quadrotor_eap.app.plotting import FIGURE_DPI, save_figure


def _assert_saved_without_pyplot(code):
    """Run ``code`` (it prints whether its file was saved and whether pyplot got imported) in a fresh
    interpreter: saved, and no pyplot."""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["True", "False"]


def test_a_bare_figure_is_saved_at_the_one_resolution_without_pyplot(tmp_path):
    """A ``matplotlib.figure.Figure`` (no pyplot, as vehicle sizing makes it) lands in a new folder with
    figsize x FIGURE_DPI pixels; saving it imports no pyplot (the user's backend stays as it is)."""
    code = (
        "import sys; from matplotlib.figure import Figure; from quadrotor_eap.app.plotting import save_figure; "
        "f = Figure(figsize=(4.0, 2.5)); f.add_subplot().plot([0, 1]); "
        f"p = save_figure(f, {str(tmp_path / 'new' / 'dir' / 'f.png')!r}); "
        "print(p.is_file(), 'matplotlib.pyplot' in sys.modules)"
    )
    _assert_saved_without_pyplot(code)
    h, w = mpimg.imread(tmp_path / "new" / "dir" / "f.png").shape[:2]
    assert (w, h) == (round(4.0 * FIGURE_DPI), round(2.5 * FIGURE_DPI))


def test_a_pyplot_figure_is_closed(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, _ax = plt.subplots()
    assert fig.number in plt.get_fignums()
    p = save_figure(fig, tmp_path / "g.png")
    assert p == tmp_path / "g.png" and p.is_file()
    assert fig.number not in plt.get_fignums()


def test_the_study_figures_leave_the_backend_and_pyplot_alone(tmp_path):
    """Importing the figure module and drawing a paper figure (Fig. 15, the HX maps) imports no pyplot
    (so selects no backend): a user's script or notebook keeps its own."""
    code = (
        "import sys; "
        "from quadrotor_eap.app import figures, plotting; "
        "fig, axes = plotting.subplots(1, 2, figsize=(4.0, 2.0), constrained_layout=True); "
        "axes[0].plot([0, 1]); "
        f"p = plotting.save_figure(fig, {str(tmp_path / 'h.png')!r}); "
        "print(p.is_file(), 'matplotlib.pyplot' in sys.modules)"
    )
    _assert_saved_without_pyplot(code)
