"""The plausibility checks of the seated rear impact (issue 17 section 4), from the cases' results."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from spine_model.calibration.thoracolumbar import sagittal_range_of_motion
from spine_model.cases.seat import PENETRATION_LIMIT_MM
from spine_model.validation.rows import rotation_multiples


def seat_checks_table(cases_dir) -> pd.DataFrame:
    """The plausibility checks of issue 17 section 4 per rear-impact case under ``cases_dir``
    (results/cases/rear_impact_whole_spine_*/metrics.csv, run.csv): largest seat penetration
    (< 20 mm), worst thoracolumbar level as a multiple of its range (<= 1.5), the head's clearance
    to the seat back below its top (>= 0) and to the head restraint (> -20 mm), the peak T1 and head
    rotations relative to the pelvis, the settled speed and the wall time."""
    rows = []
    ranges = sagittal_range_of_motion()
    for case_dir in sorted(Path(cases_dir).glob("rear_impact_whole_spine_*")):
        path = case_dir / "metrics.csv"
        if not path.is_file():
            continue
        metrics = pd.read_csv(path)
        value = metrics.set_index("metric")["value"]
        if "max_seat_penetration_mm" not in value:
            continue
        multiples = rotation_multiples(metrics, ranges)
        worst = multiples.loc[multiples["multiple"].idxmax()]
        restraint = value.get("min_head_clearance_restraint_mm", np.nan)
        run = case_dir / "run.csv"
        wall = float(pd.read_csv(run)["wall_s"].iloc[0]) if run.is_file() else np.nan
        checks = [value["max_seat_penetration_mm"] < PENETRATION_LIMIT_MM, worst["multiple"] <= 1.5,
                  value["min_head_clearance_seat_back_below_top_mm"] >= 0.0,
                  not restraint < -PENETRATION_LIMIT_MM]
        rows.append({"case": case_dir.name, "max penetration [mm]": value["max_seat_penetration_mm"],
                     "worst level": f"{worst['level']} {worst['direction']}", "x range": worst["multiple"],
                     "head clearance seat back [mm]": value["min_head_clearance_seat_back_below_top_mm"],
                     "head clearance restraint [mm]": restraint,
                     "T1 rel. pelvis [deg]": value["min_t1_rotation_deg"],
                     "head rel. pelvis [deg]": value["min_head_rotation_deg"],
                     "head rel. T1 [deg]": value["min_head_rotation_t1_deg"],
                     "settled speed [m/s]": value["settled_max_speed_m_s"], "wall [s]": wall,
                     "checks": "pass" if all(checks) else "FAIL"})
    return pd.DataFrame(rows)
