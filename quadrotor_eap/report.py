"""The comparison table: every number the paper's Section IV states, beside ours.

``write_comparison(out_dir)`` reads the study CSVs in ``out_dir`` and writes ``comparison.md``;
``update_readme(readme, out_dir)`` replaces the block between ``<!-- comparison -->`` markers of the
README with it (``quadrotor-eap report``). Numbers are generated; only the one-line causes of the
differences above 5 % are written by hand (``CAUSES``), and they are printed only where the generated
difference exceeds 5 %.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .paper import PAPER
from .studies import read_csv

__all__ = ["comparison_rows", "write_comparison", "update_readme", "CAUSES"]

#: why our number differs from the paper's (README "Differences" explains each in full)
CAUSES = {
    "range_peaker_electric": "our all-engine design burns PSFC 0.82 at cruise (54% power, constant speed); "
                             "the cruise-sized peaker engine runs at full power (0.66), a gain the paper does not show",
    "range_backup_electric": "same fuel economy as the all-engine design with ~1100 lbm of fuel; the paper's 83 nmi "
                             "is not recoverable from its own weights (see README)",
    "weight_backup_full": "our cables and breakers are lighter than NPSL's (electrical 238 vs 265 lbm), gearboxes "
                          "rated for both sources",
    "c_rate_peaker_electric": "our battery holds only the hover/climb excess energy and is power-limited "
                              "(2 kW/kg assumption = 5/h)",
    "c_rate_all_electric": "one definition for all (chemical peak power / full capacity); per 80% usable capacity "
                           "it would be 1.85 (MODEL_NOTES sec. 4)",
    "c_rate_peaker_engine": "same definition as all-electric (full capacity); per 80% usable capacity it would be 1.06",
    "weight_electrical_all_electric": "cables: 4 A/mm^2 copper (36 lbm) vs NPSL's heavier rule (~69 lbm)",
    "range_all_electric_power_1p1": "the paper's -23% for +10% power is steeper than energy arithmetic allows "
                                    "(battery mass falls only by the added hardware)",
    "range_all_electric_power_0p9": "same: range scales ~1/power plus the hardware-weight change",
    "weight_all_electric_power_1p1": "ours scale with power (+9%); the paper's Fig. 13 values are offset from its "
                                     "own Fig. 10 weights (nominal all-electric 570 lbm)",
    "weight_all_electric_power_0p9": "the paper's -10% value (575) exceeds its nominal all-electric hardware (570)",
    "weight_all_engine_power_0p9": "the paper's -10% value (590) is only 2% below its nominal ~600 lbm",
    "weight_max_power_1p1": "the paper's maximum implies a hump at intermediate h; our weights are near-linear in h",
    "weight_min_power_0p9": "same as above, at -10% power",
    "tms_cruise_coolant_temperature": "cruise coolant depends on the design pump-inlet temperature (105 degF "
                                      "default), an input the paper does not state",
}


def _find(rows, **kw):
    for r in rows:
        if all((abs(r.get(k, math.nan) - v) < 1e-9) if isinstance(v, float) else r.get(k) == v
               for k, v in kw.items()):
            return r
    return None


def comparison_rows(out_dir: str | Path) -> list[dict]:
    """(key, description, paper, ours, units, rel. difference, cause) for every available number."""
    out = Path(out_dir)

    def rows(name):
        p = out / f"{name}.csv"
        return read_csv(p) if p.is_file() else []

    hyb, pk, bk = rows("hybridization"), rows("peaker"), rows("backup")
    ps, te, tp = rows("power-sensitivity"), rows("tms-effect"), rows("tms-points")
    ours: dict[str, float] = {}

    def put(key, row, col):
        if row is not None and row.get("converged", False):
            ours[key] = row[col]

    h0, h1 = _find(hyb, case_hybridization=0.0), _find(hyb, case_hybridization=1.0)
    h09 = _find(hyb, case_hybridization=0.9)
    put("range_all_engine", h0, "range_nmi")
    put("range_all_electric", h1, "range_nmi")
    for name in ("peaker-electric", "peaker-engine"):
        put(f"range_{name.replace('-', '_')}", _find(pk, configuration=name), "range_nmi")
        put(f"c_rate_{name.replace('-', '_')}", _find(pk, configuration=name), "c_rate_max")
    for name in ("backup-electric", "backup-engine"):
        put(f"range_{name.replace('-', '_')}", _find(bk, configuration=name), "range_nmi")
        put(f"c_rate_{name.replace('-', '_')}", _find(bk, configuration=name), "c_rate_max")
    put("weight_backup_full", _find(bk, configuration="backup-electric"), "weight_hardware_lbm")
    put("c_rate_all_electric", h1, "c_rate_max")
    put("weight_gearbox", h0, "weight_gearbox_lbm")
    put("weight_engine_all_engine", h0, "weight_engine_lbm")
    put("weight_electrical_all_electric", h1, "weight_electrical_lbm")
    put("weight_tms_all_electric", h1, "weight_tms_lbm")
    put("psfc_all_engine", h0, "psfc_design_lbm_per_hp_hr")
    p_e = _find(pk, configuration="peaker-electric")
    put("psfc_peaker", p_e, "psfc_design_lbm_per_hp_hr")
    put("psfc_h_above_0p9", h09, "psfc_design_lbm_per_hp_hr")
    put("range_all_electric_no_tms_weight", _find(te, label="TMS weight neglected"), "range_nmi")
    put("range_all_electric_no_tms", _find(te, label="TMS neglected"), "range_nmi")
    for s, tag in ((1.1, "1p1"), (0.9, "0p9")):
        put(f"range_all_electric_power_{tag}", _find(ps, case_hybridization=1.0, case_power_scale=s), "range_nmi")
        put(f"range_all_engine_power_{tag}", _find(ps, case_hybridization=0.0, case_power_scale=s), "range_nmi")
        put(f"weight_all_electric_power_{tag}", _find(ps, case_hybridization=1.0, case_power_scale=s),
            "weight_hardware_lbm")
        put(f"weight_all_engine_power_{tag}", _find(ps, case_hybridization=0.0, case_power_scale=s),
            "weight_hardware_lbm")
    for s, key in ((1.1, "weight_max_power_1p1"), (0.9, "weight_min_power_0p9")):
        vals = [r["weight_hardware_lbm"] for r in ps if abs(r["case_power_scale"] - s) < 1e-9 and r["converged"]]
        if vals:
            ours[key] = float(np.max(vals))
    cr = _find(tp, point="cruise")
    if cr is not None:
        ours["tms_cruise_coolant_temperature"] = cr["T_pump_in_degF"]
    table = []
    for key, pv in PAPER.items():
        v = ours.get(key, math.nan)
        if pv.kind == "bound":
            rel = math.nan
            ok = v > pv.value if math.isfinite(v) else False
            diff = "meets" if ok else "misses"
        elif pv.units == "degF":
            rel = (v - pv.value) / (pv.value + 459.67)   # relative to the absolute temperature
            diff = f"{100 * rel:+.1f}%"
        else:
            rel = (v - pv.value) / pv.value
            diff = f"{100 * rel:+.1f}%"
        cause = CAUSES.get(key, "") if (math.isfinite(rel) and abs(rel) > 0.05) else ""
        if math.isfinite(rel) and abs(rel) > 0.05 and not cause:
            cause = "(no cause recorded: see README)"
        table.append(dict(key=key, where=pv.where, note=pv.note, paper=pv.value, ours=v, units=pv.units,
                          diff=diff, rel=rel, cause=cause, kind=pv.kind))
    return table


def _md(table) -> str:
    lines = ["| quantity | paper | ours | units | difference | cause of a difference > 5% |",
             "| --- | ---: | ---: | --- | ---: | --- |"]
    for t in table:
        name = t["key"].replace("_", " ")
        if t["note"]:
            name += f" ({t['note']})"
        paper = ("> " if t["kind"] == "bound" else "") + f"{t['paper']:g}"
        ours = f"{t['ours']:.3g}" if math.isfinite(t["ours"]) else "n/a"
        lines.append(f"| {name} | {paper} | {ours} | {t['units']} | {t['diff'] if math.isfinite(t['ours']) else ''}"
                     f" | {t['cause']} |")
    return "\n".join(lines)


def write_comparison(out_dir: str | Path) -> Path:
    """Write ``comparison.md`` (and return its path)."""
    p = Path(out_dir) / "comparison.md"
    p.write_text(_md(comparison_rows(out_dir)) + "\n")
    return p


def update_readme(readme: str | Path, out_dir: str | Path) -> Path:
    """Replace the README block between ``<!-- comparison -->`` and ``<!-- /comparison -->``."""
    readme = Path(readme)
    text = readme.read_text()
    start, end = "<!-- comparison -->", "<!-- /comparison -->"
    if start not in text or end not in text:
        raise ValueError(f"{readme}: no {start} ... {end} block to replace")
    table = _md(comparison_rows(out_dir))
    head, rest = text.split(start, 1)
    _, tail = rest.split(end, 1)
    readme.write_text(f"{head}{start}\n{table}\n{end}{tail}")
    return readme
