"""Calibration outputs of the pipeline: the cervical calibration tables, the flexibility cases beside
Panjabi 2001, the thoracolumbar error table.
"""
from __future__ import annotations

import time
from pathlib import Path

import pandas as pd

from spine_model.calibration import cervical, thoracolumbar
from spine_model.cases.segment import flexibility_curve
from spine_model.cases.writer import REPO, model_for, write_case
from spine_model.io import atomic_write_csv, atomic_write_text
from spine_model.model.parameters import DATA_DIR, resolve_model


def write_flexibility_case(config: dict, level: str, out_dir: Path, calibrated: Path | None = None,
                           articulation_nodes: Path | None = None, reference: Path | None = None) -> pd.DataFrame:
    """+/-1 Nm flexibility curves of one level in the three directions, beside Panjabi 2001
    (``reference``, default the repository's reference_data file)."""
    model = model_for(config, calibrated, articulation_nodes)
    steps = config["calibration"]["load_steps"]
    reference = Path(reference) if reference is not None else REPO / cervical.REFERENCE
    points, errors = cervical.calibration_check(model, reference, steps, levels=[level])
    curves = pd.concat([flexibility_curve(model, level, d, 1.0, steps) for d in cervical.DIRECTIONS])
    write_case(out_dir, model, {"curve.csv": curves, "points.csv": points, "errors.csv": errors})
    return errors


def write_calibration(config: dict, out_dir: Path, reference: Path | None = None,
                      start_table: Path | None = None, nightingale: Path | None = None) -> pd.DataFrame:
    """Run the calibration from ``start_table`` (default spine_model/model/data/calibration_start.csv) to
    ``reference`` (default the repository's Panjabi 2001 file) and ``nightingale`` (default the
    repository's Nightingale 2007 file); writes calibrated_parameters.csv and articulation_nodes.csv."""
    reference = Path(reference) if reference is not None else REPO / cervical.REFERENCE
    nightingale = Path(nightingale) if nightingale is not None else REPO / cervical.NIGHTINGALE
    start_table = Path(start_table) if start_table is not None else DATA_DIR / "calibration_start.csv"
    nodes = cervical.articulation_nodes(cervical.load_reference(reference))
    base = resolve_model(config.get("model_overrides", {}), calibrated=start_table, articulation_nodes=nodes)
    start = time.perf_counter()
    table, nodes = cervical.calibrate(reference, config["calibration"]["load_steps"], base,
                                         nightingale_path=nightingale,
                                         panjabi_band_deg=config["tolerances"]["calibration_rom_error_deg"]["upper"])
    wall = time.perf_counter() - start
    out_dir = Path(out_dir)
    header = (f"# Calibrated by spine_model.calibration.cervical to Panjabi 2001 ({cervical.REFERENCE}) and Nightingale 2007 "
              f"({cervical.NIGHTINGALE}); {wall:.0f} s on this machine.\n")
    atomic_write_text(out_dir / "calibrated_parameters.csv", header + table.to_csv(index=False, lineterminator="\n"))
    atomic_write_text(out_dir / "articulation_nodes.csv",
                      "# Upper cervical articulation laws from the Panjabi 2001 loading branches, flexion / extension "
                      "fitted jointly with Nightingale 2007 O-C2 (spine_model.calibration.cervical).\n"
                      + nodes.to_csv(index=False, lineterminator="\n"))
    return table


def write_thoracolumbar_errors(config: dict, out: Path, root: Path = REPO) -> pd.DataFrame:
    """Model vs the thoracic and lumbar segment data under ``root``/reference_data, per level and
    direction (:func:`spine_model.calibration.thoracolumbar.error_table`)."""
    table = thoracolumbar.error_table(model_for(config), Path(root))
    atomic_write_csv(Path(out), table)
    return table
