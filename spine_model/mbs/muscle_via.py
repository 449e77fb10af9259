"""Curved neck-muscle paths: via points that tie a muscle to the vertebrae it passes.

Why (docs/diagnosis_nbdl_controller.md, 2026-12-18 section): the HYOID 1.2 paths are straight
lines between their attachments (no via points, no wrapping in the .osim;
``muscle_provenance.yaml`` caveats). At the NBDL 15 g poses the straight lines of the long
extensors cut anterior to the lower cervical level centres once the neck flexes: at 166 ms (head
98 deg) the 40 extensors at full activation give +8.2 N m (FLEXION) at C6-C7 instead of -29.1 N m
upright, and 14 of them have a zero or flexing moment arm at C5-C6 and C6-C7. Real neck muscles
cannot leave the column like this: the posterior ones lie on the laminae and are held by the
nuchal ligament and the deep cervical fascia, the anterior ones lie on the vertebral bodies.

The remedy of multi-segment neck models: "curved" muscles, attached to every vertebra they pass
(van der Horst MJ 2002, Human head neck response in frontal, lateral and rear end impact loading,
PhD thesis, Eindhoven University of Technology: the MADYMO head-neck model's curved muscles;
recalled, the thesis is not in ../shared). Here: for every muscle and every cervical vertebra
strictly between its highest and lowest attached body that carries none of its points, a via
point fixed to that vertebra where the muscle's rest path crosses the height (global z) of the
vertebra's CG, on the segment whose end bodies bracket the vertebra in the chain. At the rest geometry the via points lie on the straight path, so the rest lengths,
the rest moment arms, the tonic activation and every muscle parameter are unchanged; the paths
only differ once the vertebrae rotate relative to each other.

ASSUMPTION: every such muscle is tied to the vertebra it passes, in every direction (frictionless
via point, tension equal along the path, :mod:`spine_model.laws.muscle_paths`); the range is bounded by
the straight paths (no via points: ``curved_muscle_paths`` off, the sensitivity row).
"""
from __future__ import annotations

import numpy as np
import pandas as pd

#: the cervical chain from the head down: the vertebrae a muscle can be tied to lie strictly
#: between its highest and lowest attached body
CHAIN = ("C0", "C1", "C2", "C3", "C4", "C5", "C6", "C7", "T1")
VIA_KIND = "via (curved path)"


def curved_paths(paths: pd.DataFrame, cg_z: dict[str, float]) -> pd.DataFrame:
    """``paths`` (muscle_paths.csv layout) with the via points of the module text added and the
    point indices renumbered origin to insertion. ``cg_z``: the CG height [m] of every body of
    :data:`CHAIN` (upright reference geometry). Muscles with points outside the chain keep their
    path unchanged. Raises if a body of the chain has no CG height."""
    missing = [b for b in CHAIN if b not in cg_z]
    if missing:
        raise ValueError(f"curved muscle paths: no CG height for {missing}")
    out = []
    for name, rows in paths.groupby("muscle", sort=False):
        rows = rows.sort_values("point_index")
        bodies = list(rows["body"].astype(str))
        if any(b not in CHAIN for b in bodies):
            out.append(rows)
            continue
        levels = [CHAIN.index(b) for b in bodies]
        top, bottom = min(levels), max(levels)
        passed = [CHAIN[k] for k in range(top + 1, bottom) if CHAIN[k] not in bodies]
        points = rows[["x_m", "y_m", "z_m"]].to_numpy(float)
        new_rows = [rows.iloc[0].to_dict()]
        for k, (a, b) in enumerate(zip(points[:-1], points[1:])):
            row_b = rows.iloc[k + 1].to_dict()
            lo, hi = sorted((a[2], b[2]))
            between = sorted((CHAIN.index(bodies[k]), CHAIN.index(bodies[k + 1])))
            crossings = []
            for body in passed:
                z = cg_z[body]
                if between[0] < CHAIN.index(body) < between[1] and lo < z < hi:
                    s = (z - a[2]) / (b[2] - a[2])
                    crossings.append((s, body, a + s * (b - a)))
            for s, body, point in sorted(crossings, key=lambda c: c[0]):
                via = dict(row_b)
                via.update(body=body, x_m=float(point[0]), y_m=float(point[1]), z_m=float(point[2]),
                           osim_body="", osim_point_name="", kind=VIA_KIND,
                           source=f"spine_model.mbs.muscle_via: on the rest path at the height of the {body} CG "
                                  "(ASSUMPTION: curved path)")
                new_rows.append(via)
                passed.remove(body)
            new_rows.append(row_b)
        table = pd.DataFrame(new_rows)
        table["point_index"] = np.arange(len(table))
        out.append(table)
    return pd.concat(out, ignore_index=True)


def model_curved_paths(model, paths: pd.DataFrame | None = None) -> pd.DataFrame:
    """:func:`curved_paths` of ``paths`` (default the package table) with the CG heights of ``model``."""
    from spine_model.mbs.musculature import load_muscle_tables

    if paths is None:
        _, paths = load_muscle_tables()
    return curved_paths(paths, {b: float(np.asarray(model.body(b)["cg"], dtype=float)[2]) for b in CHAIN})
