"""Command-line interface: ``quadrotor-eap <command>``.

Commands
--------
config   print every assumption (value, units, source), after optional TOML overrides
study    run a study (``quadrotor-eap study --help`` lists them)
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from .config import ConfigError, load_config

os.environ.setdefault("OPENMDAO_REPORTS", "0")

STUDIES: dict[str, str] = {
    "hx-sizing": "paper Fig. 3: heat-exchanger volume, AU and weight vs rejected heat (25-275 hp)",
}


def _cmd_config(args) -> int:
    cfg = load_config(args.config_file)
    w = max(len(r[0]) for r in cfg.rows())
    for path, value, units, doc, source in cfg.rows():
        v = f"{value:g}" if isinstance(value, float) else str(value)
        print(f"{path:<{w}}  {v:>10} {units or '':<10}  {doc}  [{source}]")
    return 0


def _cmd_study(args) -> int:
    cfg = load_config(args.config_file)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    name = args.name
    if name == "hx-sizing":
        from .tms.hx_sizing import hx_sizing_study
        hx_sizing_study(out, cfg=cfg)
    else:  # argparse restricts the choices; keep a clear message for API misuse
        raise ConfigError(f"study: unknown study {name!r} (known: {', '.join(STUDIES)})")
    print(f"study {name}: results in {out}/")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="quadrotor-eap", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)

    c = sub.add_parser("config", help="print every assumption with units and source")
    c.add_argument("--config-file", metavar="FILE.toml", help="TOML overrides of the assumptions")
    c.set_defaults(func=_cmd_config)

    s = sub.add_parser("study", help="run a study",
                       description="\n".join(f"{k:<12} {v}" for k, v in STUDIES.items()),
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    s.add_argument("name", choices=sorted(STUDIES), metavar="NAME", help=", ".join(sorted(STUDIES)))
    s.add_argument("--out", default="study_out", metavar="DIR", help="output folder (default: study_out)")
    s.add_argument("--config-file", metavar="FILE.toml", help="TOML overrides of the assumptions")
    s.set_defaults(func=_cmd_study)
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
