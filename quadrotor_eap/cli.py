"""Command-line interface: ``quadrotor-eap <command>``.

Commands
--------
design   size and fly one configuration; print a summary, optionally write JSON
study    run a study (``quadrotor-eap study --help`` lists them)
report   write the comparison table with the paper (and update the README's)
n2       write the N2 diagram of the integrated model (HTML)
config   print every assumption (value, units, source), after optional TOML overrides
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

from .config import ConfigError, load_config

os.environ.setdefault("OPENMDAO_REPORTS", "0")

def _cmd_config(args) -> int:
    cfg = load_config(args.config_file)
    w = max(len(r[0]) for r in cfg.rows())
    for path, value, units, doc, source in cfg.rows():
        v = f"{value:g}" if isinstance(value, float) else str(value)
        print(f"{path:<{w}}  {v:>10} {units or '':<10}  {doc}  [{source}]")
    return 0


def _arch_arg(args) -> str:
    if args.hybridization is not None and args.config is not None:
        raise ConfigError("design: give --hybridization or --config, not both")
    if args.config is not None:
        return args.config
    h = 1.0 if args.hybridization is None else args.hybridization
    return f"h={h}"


def _cmd_design(args) -> int:
    from .model import QuadrotorModel
    cfg = load_config(args.config_file)
    res = QuadrotorModel(cfg).run(_arch_arg(args), power_scale=args.power_scale)
    print(res.summary())
    if args.json:
        res.to_json(args.json)
        print(f"wrote {args.json}")
    return 0 if res.converged else 1


def _cmd_n2(args) -> int:
    import openmdao.api as om

    from .model import QuadrotorModel
    cfg = load_config(args.config_file)
    m = QuadrotorModel(cfg)
    p = m.problem(with_tms=True)
    om.n2(p, outfile=args.out, show_browser=False)
    print(f"wrote {args.out}")
    return 0


def _cmd_study(args) -> int:
    from .studies import run_study
    cfg = load_config(args.config_file)
    out = Path(args.out)
    t0 = time.perf_counter()
    run_study(args.name, out, cfg=cfg, progress=not args.quiet, resume=args.resume)
    print(f"study {args.name}: results in {out}/ ({time.perf_counter() - t0:.1f} s)")
    return 0


def _cmd_report(args) -> int:
    from .report import update_readme, write_comparison
    p = write_comparison(args.out)
    print(f"wrote {p}")
    if args.readme:
        update_readme(args.readme, args.out)
        print(f"updated the comparison table in {args.readme}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="quadrotor-eap", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)

    d = sub.add_parser("design", help="size and fly one configuration")
    d.add_argument("--hybridization", type=float, metavar="H",
                   help="battery share of the power, 0 (all engine) to 1 (all electric); default 1")
    d.add_argument("--config", metavar="NAME",
                   help="peaker-electric, peaker-engine, backup-electric, backup-engine (or all-engine, "
                        "all-electric, h=H)")
    d.add_argument("--power-scale", type=float, default=None, metavar="S", help="multiplies every power demand")
    d.add_argument("--config-file", metavar="FILE.toml", help="TOML overrides of the assumptions")
    d.add_argument("--json", metavar="FILE", help="write the result as JSON")
    d.set_defaults(func=_cmd_design)

    n = sub.add_parser("n2", help="write the N2 diagram of the integrated model")
    n.add_argument("--out", default="n2.html", metavar="FILE.html")
    n.add_argument("--config-file", metavar="FILE.toml", help="TOML overrides of the assumptions")
    n.set_defaults(func=_cmd_n2)

    c = sub.add_parser("config", help="print every assumption with units and source")
    c.add_argument("--config-file", metavar="FILE.toml", help="TOML overrides of the assumptions")
    c.set_defaults(func=_cmd_config)

    from .studies import STUDIES
    s = sub.add_parser("study", help="run a study (CSV, SQLite case file, figures)",
                       description="\n".join(f"{k:<18} {v[1]}" for k, v in STUDIES.items()),
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    s.add_argument("name", choices=list(STUDIES), metavar="NAME", help=", ".join(STUDIES))
    s.add_argument("--out", default="study_out", metavar="DIR", help="output folder (default: study_out)")
    s.add_argument("--config-file", metavar="FILE.toml", help="TOML overrides of the assumptions")
    s.add_argument("--resume", action="store_true", help="keep finished cases in DIR and run only the missing")
    s.add_argument("--quiet", action="store_true", help="no progress display")
    s.set_defaults(func=_cmd_study)

    r = sub.add_parser("report", help="write the paper comparison table from a study folder")
    r.add_argument("--out", default="study_out", metavar="DIR", help="folder of `study all` (default: study_out)")
    r.add_argument("--readme", metavar="README.md", help="also replace the table in this README")
    r.set_defaults(func=_cmd_report)
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (ConfigError, FileNotFoundError) as exc:
        print(f"quadrotor-eap: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
