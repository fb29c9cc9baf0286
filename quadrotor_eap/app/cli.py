"""Command-line interface: ``quadrotor-eap <command>``.

Commands
--------
design   size and fly one configuration; print a summary, optionally write JSON
study    run a study (``quadrotor-eap study --help`` lists them)
report   write the comparison table with the paper (and update the generated blocks of the README and docs)
optimize SLSQP sizing of the hybrid system and its TMS with exact gradients
n2       write the N2 diagram of the integrated model (HTML)
config   print every assumption (value, units, source), after optional TOML overrides
"""

from __future__ import annotations

import argparse
import gc
import math
import os
import sys
import time
from pathlib import Path

# quadrotor_eap.config (OpenMDAO's units, SciPy) is imported by the commands, after main() paused the
# garbage collector


def _out_dir(flag: str, path) -> Path:
    """The output folder ``path`` of ``flag``, created and checked writable before any work: a
    one-line ConfigError naming ``flag`` if it is a file, cannot be created or cannot be written."""
    import tempfile

    from ..config import ConfigError

    out = Path(path)
    if out.exists() and not out.is_dir():
        raise ConfigError(f"{flag} {path}: is an existing file, not a folder")
    try:
        out.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=out):
            pass
    except OSError as exc:
        raise ConfigError(f"{flag} {path}: cannot write there ({exc.strerror or exc})") from None
    return out


def _out_file(flag: str, path) -> None:
    """The output file ``path`` of ``flag`` (or None: nothing to write) can be written, checked before
    any work (a file that did not exist is not left behind): a one-line ConfigError naming ``flag``."""
    from ..config import ConfigError

    if path is None:
        return
    p = Path(path)
    if p.is_dir():
        raise ConfigError(f"{flag} {path}: is a folder, not a file")
    existed = p.exists()
    try:
        with open(p, "a"):
            pass
    except OSError as exc:
        raise ConfigError(f"{flag} {path}: cannot write there ({exc.strerror or exc})") from None
    if not existed:
        p.unlink()


def _cmd_config(args) -> int:
    from ..config import load_config

    cfg = load_config(args.config_file)
    w = max(len(r[0]) for r in cfg.rows())
    for path, value, units, doc, source in cfg.rows():
        v = f"{value:g}" if isinstance(value, float) else str(value)
        print(f"{path:<{w}}  {v:>10} {units or '':<10}  {doc}  [{source}]")
    return 0


def _arch_arg(args) -> str:
    from ..config import ConfigError

    if args.hybridization is not None and args.config is not None:
        raise ConfigError("design: give --hybridization or --config, not both")
    if args.config is not None:
        return args.config
    h = 1.0 if args.hybridization is None else args.hybridization
    return f"h={h}"


def _cmd_design(args) -> int:
    from ..config import load_config
    from .runner import QuadrotorModel

    cfg = load_config(args.config_file)
    arch = _arch_arg(args)
    _out_file("--json", args.json)
    res = QuadrotorModel(cfg).run(arch, power_scale=args.power_scale)
    print(res.summary())
    scales = {loop: getattr(cfg.tms, f"{loop}_loop_design_heat_scale") for loop in ("motor", "battery")}
    if any(v != 1.0 for v in scales.values()) and not res.temperature_limits_ok:
        print(
            "  note: this TMS is sized to the dynamic mission (design heat scale "
            + ", ".join(f"{k} loop {v:.3g}" for k, v in scales.items())
            + "), not by the steady top-of-climb rule: the node temperatures above are steady states the "
            "thermal masses do not reach in the climb. Its limits in time: `quadrotor-eap study dynamic "
            "--toml FILE` (README, 'The TMS sized against the mission it flies')."
        )
    if args.json:
        res.to_json(args.json)
        print(f"wrote {args.json}")
    return 0 if res.converged else 1


#: command-line options of ``optimize`` a problem may accept (its record's ``options``): the
#: argparse destination and how to read it
_PROBLEM_OPTIONS = {
    "hybridization": lambda v: v,
    "time_steps": lambda v: _floats(v),
    "preheat_leverage": lambda v: _floats(v),
}


def _cmd_optimize(args) -> int:
    from ..config import ConfigError, load_config
    from .optimization.registry import get_problem

    cfg = load_config(args.config_file)
    try:
        rec = get_problem(args.problem, legacy=args.legacy)
    except ValueError as exc:
        raise ConfigError(str(exc)) from None
    given = {k: getattr(args, k) for k in _PROBLEM_OPTIONS if getattr(args, k) is not None}
    extra = sorted(set(given) - set(rec.options))
    if extra:
        flags = ", ".join("--" + k.replace("_", "-") for k in extra)
        raise ConfigError(f"optimize --problem {rec.name}{' --legacy' if args.legacy else ''}: {flags} does not apply")
    out = _out_dir("--out", args.out)
    _out_file("--json", args.json)
    opts = {k: _PROBLEM_OPTIONS[k](v) for k, v in given.items()}
    res = rec.runner()(rec, cfg, json_path=args.json, out_dir=out, verbose=True, **opts)
    if args.json:
        print(f"wrote {args.json}")
    return 0 if res.get("success") else 1


def _floats(text: str | None) -> tuple[float, ...]:
    """``"20,10,5"`` -> (20.0, 10.0, 5.0); None or "" -> ()."""
    return tuple(float(v) for v in text.split(",") if v.strip()) if text else ()


def _cmd_n2(args) -> int:
    import openmdao.api as om

    from ..config import load_config
    from .runner import QuadrotorModel

    cfg = load_config(args.config_file)
    _out_file("--out", args.out)
    m = QuadrotorModel(cfg)
    p = m.problem()
    om.n2(p, outfile=args.out, show_browser=False)
    print(f"wrote {args.out}")
    return 0


def _cmd_study(args) -> int:
    from ..config import load_config
    from .studies import run_study

    cfg = load_config(args.config_file)
    out = _out_dir("--out", args.out)
    t0 = time.perf_counter()
    opts = {"uncertainty": args.uncertainty, "base_samples": args.base_samples, "seed": args.seed}
    opts["gross_weight"] = True if args.gross_weight else None
    run_study(args.name, out, cfg=cfg, progress=not args.quiet, resume=args.resume, options=opts)
    from .parallel import is_root, rank_size

    if is_root():
        n = rank_size()[1]
        print(
            f"study {args.name}: results in {out}/ ({time.perf_counter() - t0:.1f} s"
            f"{f' on {n} MPI ranks' if n > 1 else ''})"
        )
    return 0


def _report_files(args) -> list[Path]:
    """The README and the documentation pages whose generated blocks ``report`` rewrites or checks."""
    from ..config import ConfigError
    from .report import block_files

    docs = Path(args.docs) if args.docs else Path(args.readme).resolve().parent / "docs"
    if not docs.is_dir():
        raise ConfigError(f"report: --docs {str(docs)!r} is not a folder (the documentation with the results pages)")
    return [Path(args.readme), *block_files(docs)]


def _cmd_report(args) -> int:
    from ..config import ConfigError
    from .report import BlockLayoutError, StaleReadme, update_readme, write_comparison

    if not Path(args.out).is_dir():
        raise ConfigError(f"report: no output folder {args.out!r} (run `quadrotor-eap study readme --out {args.out}`)")
    if (args.check or args.docs) and not args.readme:
        raise ConfigError("report: --check and --docs need --readme FILE")
    if not args.check:
        _out_dir("--out", args.out)
        _out_file("--readme", args.readme)
    files = _report_files(args) if args.readme else []
    if not args.check:
        print(f"wrote {write_comparison(args.out)}")
    if files:
        names = ", ".join(map(str, files))
        try:
            changed = update_readme(files, args.out, check=args.check)
        except BlockLayoutError as exc:
            raise ConfigError(f"report: {exc}") from None
        except (KeyError, FileNotFoundError) as exc:
            raise ConfigError(f"report: an output the README needs is missing: {exc}") from None
        except StaleReadme as exc:
            sys.stderr.write(f"quadrotor-eap: {exc}\n")
            return 1
        if args.check:
            print(f"{names}: every generated block is up to date")
        else:
            print(f"{names}: regenerated {', '.join(changed) if changed else 'nothing (already up to date)'}")
    return 0


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error (the offending flag and what it accepts) and exit code 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _number(lo: float | None = None, hi: float | None = None, what: str = "a number"):
    """argparse type: a finite float, optionally in [lo, hi] (the message names the range)."""

    def conv(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
        if not math.isfinite(v) or (lo is not None and v < lo) or (hi is not None and v > hi):
            rng = f" in [{lo:g}, {hi:g}]" if lo is not None and hi is not None else ""
            raise argparse.ArgumentTypeError(f"expected {what}{rng}, got {text!r}")
        return v

    conv.__name__ = what
    return conv


def _add_config_file(parser) -> None:
    """The ``--config-file`` (``--toml``) option every sub-command that builds a model takes."""
    parser.add_argument("--config-file", "--toml", metavar="FILE.toml", help="TOML overrides of the assumptions")


def _add_design(sub) -> None:
    """``design``: size and fly one configuration."""
    from ..inputs import HYBRIDIZATION_RANGE, POWER_SCALE_RANGE

    d = sub.add_parser("design", help="size and fly one configuration")
    d.add_argument(
        "--hybridization",
        type=_number(*HYBRIDIZATION_RANGE, "a hybridization"),
        metavar="H",
        help="battery share of the power, 0 (all engine) to 1 (all electric); default 1",
    )
    d.add_argument(
        "--config",
        metavar="NAME",
        help="peaker-electric, peaker-engine, backup-electric, backup-engine (or all-engine, all-electric, h=H)",
    )
    d.add_argument(
        "--power-scale",
        type=_number(POWER_SCALE_RANGE[0], POWER_SCALE_RANGE[1], "a power scale"),
        default=None,
        metavar="S",
        help=f"multiplies every power demand ({POWER_SCALE_RANGE[0]:g} to {POWER_SCALE_RANGE[1]:g})",
    )
    _add_config_file(d)
    d.add_argument("--json", metavar="FILE", help="write the result as JSON")
    d.set_defaults(func=_cmd_design)


def _add_optimize(sub) -> None:
    """``optimize``: the registered optimization problems (``--legacy``: the h-only ones)."""
    from ..inputs import HYBRIDIZATION_RANGE
    from .optimization.registry import LEGACY_PROBLEMS, PROBLEMS  # records only: no model is imported here

    o = sub.add_parser(
        "optimize",
        help="SLSQP with exact gradients: " + ", ".join(PROBLEMS) + " (--legacy: " + ", ".join(LEGACY_PROBLEMS) + ")",
        description="\n".join(f"{k:<16} {p.help}" for k, p in PROBLEMS.items()),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    o.add_argument("--problem", choices=list(dict.fromkeys([*PROBLEMS, *LEGACY_PROBLEMS])), default="max-range")
    o.add_argument(
        "--legacy",
        action="store_true",
        help=f"the h-only problems ({', '.join(LEGACY_PROBLEMS)}) with the paper's TMS accounting",
    )
    o.add_argument(
        "--hybridization",
        type=_number(*HYBRIDIZATION_RANGE, "a hybridization"),
        default=None,
        metavar="H",
        help="start h (max-range, default 0.5) or the fixed h (min-tms-weight, default 1)",
    )
    o.add_argument("--json", metavar="FILE", help="write the result as JSON")
    o.add_argument(
        "--out",
        default="optimize_out",
        metavar="DIR",
        help="folder of the plots (transient-tms: also the design override files tms-transient-design-<conf>.toml)",
    )
    o.add_argument(
        "--time-steps",
        metavar="S,S,...",
        default=None,
        help="transient-tms: re-solve the optimum at these time steps (s), e.g. 20,10,5,2.5",
    )
    o.add_argument(
        "--preheat-leverage",
        metavar="F,F,...",
        default=None,
        help="transient-tms: re-solve at these cold-day preheat temperatures (degF), e.g. 32,50",
    )
    _add_config_file(o)
    o.set_defaults(func=_cmd_optimize)


def _add_n2(sub) -> None:
    """``n2``: the N2 diagram of the integrated model."""
    n = sub.add_parser("n2", help="write the N2 diagram of the integrated model")
    n.add_argument("--out", default="n2.html", metavar="FILE.html")
    _add_config_file(n)
    n.set_defaults(func=_cmd_n2)


def _add_config(sub) -> None:
    """``config``: every assumption with units and source."""
    c = sub.add_parser("config", help="print every assumption with units and source")
    _add_config_file(c)
    c.set_defaults(func=_cmd_config)


def _add_study(sub) -> None:
    """``study NAME``: the registered studies."""
    from .study_index import STUDIES  # the records only: no study is imported here

    s = sub.add_parser(
        "study",
        help="run a study (CSV, SQLite case file, figures)",
        description="\n".join(f"{k:<18} {st.help}" for k, st in STUDIES.items()),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    s.add_argument("name", choices=list(STUDIES), metavar="NAME", help=", ".join(STUDIES))
    s.add_argument("--out", default="study_out", metavar="DIR", help="output folder (default: study_out)")
    _add_config_file(s)
    s.add_argument("--resume", action="store_true", help="keep finished cases in DIR and run only the missing")
    s.add_argument("--quiet", action="store_true", help="no progress display")
    s.add_argument(
        "--uncertainty",
        metavar="FILE.toml",
        help="study uncertainty: declared distributions (default: the shipped file)",
    )
    s.add_argument(
        "--base-samples",
        type=int,
        metavar="N",
        help="study uncertainty: Saltelli base sample count, a power of two (default 256: N (D + 2) samples)",
    )
    s.add_argument("--seed", type=int, metavar="S", help="study uncertainty: seed of the scrambled Sobol' sequence")
    s.add_argument(
        "--gross-weight",
        action="store_true",
        help="study uncertainty: also the closed gross weight of each configuration at the design mission "
        "(mission.sizing = closed; a second sweep, several times the cost)",
    )
    s.set_defaults(func=_cmd_study)


def _add_report(sub) -> None:
    """``report``: the paper comparison and the generated blocks."""
    r = sub.add_parser("report", help="write the paper comparison table from a study folder")
    r.add_argument("--out", default="study_out", metavar="DIR", help="folder of `study all` (default: study_out)")
    r.add_argument(
        "--readme", metavar="README.md", help="also regenerate the generated blocks of the README and the docs pages"
    )
    r.add_argument(
        "--docs",
        metavar="DIR",
        help="with --readme: the documentation folder whose pages hold the other blocks (default: docs/ beside the README)",
    )
    r.add_argument("--check", action="store_true", help="with --readme: change nothing, exit 1 if a block is stale")
    r.set_defaults(func=_cmd_report)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``quadrotor-eap`` command line (every sub-command and its flags)."""
    from .. import __version__

    p = _Parser(prog="quadrotor-eap", description=__doc__.split("\n\n")[0])
    p.add_argument("--version", action="version", version=f"quadrotor-eap {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    _add_design(sub)
    _add_optimize(sub)
    _add_n2(sub)
    _add_config(sub)
    _add_study(sub)
    _add_report(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit code (0 ok, 1 a design did not converge, 2 bad input,
    130 interrupted)."""
    # The command line's own process setting, made when it runs (importing this module changes
    # nothing): the Agg backend before OpenMDAO is imported (its driver module asks matplotlib for a
    # backend at import, which with none chosen imports pyplot, ~1 s; the CLI only writes PNG files).
    # A user's own MPLBACKEND is kept. OpenMDAO's automatic reports need no setting: every Problem of
    # the package is made with reports=False.
    os.environ.setdefault("MPLBACKEND", "Agg")
    # Python's cyclic garbage collector pauses while the parser is built and, for `design`, for the
    # whole command: its start-up creates ~200,000 long-lived objects (~1,500 modules, the model's
    # 143 components and their metadata) that every full collection traverses again, ~0.2 s of the
    # command, while one design leaves ~2 MB of cyclic garbage. Any other command (sweeps that may
    # run for hours) gets the collector back as soon as its arguments are parsed; a caller's own
    # setting is restored on return.
    collecting = gc.isenabled()
    gc.disable()
    try:
        return _main(argv, collecting)
    finally:
        if collecting:
            gc.enable()


def _main(argv: list[str] | None, collecting: bool) -> int:
    from ..config import ConfigError

    try:
        args = build_parser().parse_args(argv)
    except SystemExit as exc:  # argparse: bad flag (2) or --help (0)
        return int(exc.code or 0) if not isinstance(exc.code, str) else 2
    if collecting and args.command != "design":
        gc.enable()
    try:
        return args.func(args)
    except (ConfigError, FileNotFoundError) as exc:
        print(f"quadrotor-eap: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # e.g. --out names a file, a folder without write permission
        name = f"{exc.filename}: " if getattr(exc, "filename", None) else ""
        print(f"quadrotor-eap: error: {name}{exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        where = f" in {args.out}" if getattr(args, "command", "") == "study" else ""
        print(
            f"\nquadrotor-eap: interrupted; every finished case is kept{where} "
            "(rerun with --resume to run only the missing ones)",
            file=sys.stderr,
        )
        return 130


def run() -> None:
    """The process entry point (the ``quadrotor-eap`` console script, ``python -m quadrotor_eap``):
    :func:`main` on ``sys.argv``, then exit with its code. After ``design`` (which leaves no file
    open: its JSON is written and closed) the process's objects are frozen (``gc.freeze``) before it
    exits, so the interpreter's last full collection at exit skips them (~0.2 s)."""
    argv = sys.argv[1:]
    code = main(argv)
    if argv[:1] == ["design"]:
        gc.freeze()
    sys.exit(code)


if __name__ == "__main__":  # pragma: no cover
    run()
