#!/usr/bin/env python
"""Derive the cervical posterior bony contacts (C0-C1 ... C7-T1) from the HYOID vertebra meshes.

Usage::

    python -m derivation.bony_contacts [--shared PATH] [--out DIR] [--quiet]

(default ``--shared <repo>/../shared``, ``--out <repo>/spine_model/model/data``). Writes
``bony_contacts.csv`` and ``bony_contacts_provenance.yaml``. Deterministic.

Why
---
The facet element (definition.facet_definitions) is a frictionless plane of unlimited extent: in
extension the upper vertebra can slide down and back along it without limit, and at 8.5 g the
model's C5-C6 facets slid 15 mm (the articular surfaces are about 10 mm long). In a spine, and in
the CT-derived solid model of the paper (MSC.visualNastran 4D works on the bone solids), extension
ends when bone meets bone: the laminae and spinous processes of neighbouring vertebrae, and at C7-T1
the inferior articular processes on T1. This script finds where the HYOID meshes (the same meshes
and frame as derivation/geometry.py) first meet in extension and writes one compression-only
point-on-plane contact per site for the builder (definition.bony_contact_definitions).

Method, per level (upper on lower)
----------------------------------
1. Centre of rotation c: the disc centre (spine_model.model.definition.disc_frame, from the committed
   landmarks.csv) at C2-C3 ... C7-T1, the articulation centre (joints.csv) at C0-C1 and C1-C2.
2. Candidates: the upper mesh's vertices of the posterior elements near the mid-plane (at least
   POSTERIOR_MARGIN behind c and within POSTERIOR_HALF_WIDTH of y = 0: laminae, spinous processes,
   the posterior arch of C1, the occipital squama; the articular pillars and condyles, at |y| >= 13
   mm, are left to the facet and articulation elements) that are not already inside the lower mesh
   in the reference pose (the coarse meshes overlap a little at rest; generalised winding number
   >= 0.5 = inside).
3. The upper mesh is rotated rigidly about c (about the y axis, extension = negative flexion) in
   ANGLE_STEP steps up to MAX_ANGLE; the first step at which a candidate enters the lower mesh is
   the mesh contact angle. The site = the deepest entering vertex there (exact distance to the lower
   mesh, derivation.thoracolumbar_geometry.closest_points); its point in the reference pose is the
   contact point, the outward normal of the lower mesh's closest triangle there the contact normal.
4. Symmetry: a site within MIDLINE_HALF_WIDTH of y = 0 becomes one contact on the mid-plane (y = 0,
   normal projected onto the sagittal plane); a lateral site becomes a left/right pair (mirror image).
5. Clearance (gap): the closure of the contact under the rigid rotation, closure(theta) =
   -n . ((R(theta) - I)(p - c)), at the engagement angle theta_e = max(mesh contact angle, largest
   measured extension of that level). The second term is a data constraint: the segment was
   measured to extend that far, so bone cannot have stopped it before; where the coarse generic
   meshes put the posterior elements closer than that, the data win. The largest measured
   extension (:func:`reference_extension`) is the Nightingale 2007 mean at -3.5 N m where the level
   was tested to 3.5 N m (C4-C5, C6-C7); elsewhere the level's Panjabi 2001 extension at -1 N m plus
   the Nightingale increment from -1 to -3.5 N m of its tested neighbour (ASSUMPTION: C2-C3 and
   C3-C4 take C4-C5's, C5-C6 the mean of C4-C5's and C6-C7's; C0-C1 and C1-C2 their share of the
   O-C2 increment, spine_model.calibration.cervical.upper_cervical_shares); C7-T1 (no data) takes C6-C7's.

The contact law, stiffness and damping are those of the facets (parameters.csv facet.*: assumptions).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from derivation import geometry as dg, thoracolumbar_geometry as tg
from derivation.common import run
from spine_model import REPO

LEVELS = ["C0-C1", "C1-C2", "C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7", "C7-T1"]
ARTICULATIONS = ["C0-C1", "C1-C2"]
POSTERIOR_MARGIN = 5e-3
"""m: candidate vertices lie at least this far behind the centre of rotation (x < c_x - margin)."""
POSTERIOR_HALF_WIDTH = 10e-3
"""m: candidate vertices lie within this distance of the mid-plane (|y| <= half width): the posterior
elements, not the articular pillars (facet centres at |y| = 15-20 mm, occipital condyles at 13.7 mm)."""
ANGLE_STEP = 0.05
"""deg: rotation step of the contact search."""
MAX_ANGLE = 45.0
"""deg: search range; a level without contact up to this extension gets no contact (none here)."""
MIDLINE_HALF_WIDTH = 3e-3
"""m: sites with |y| below this are mid-sagittal (spinous processes, laminae)."""
PANJABI_ROM = "reference_data/panjabi2001_cervical_flexibility/rom_1Nm.csv"
PANJABI_CURVES = "reference_data/panjabi2001_cervical_flexibility/flexibility.csv"
NIGHTINGALE = "reference_data/nightingale2007_cervical_flexibility/flexibility.csv"
# levels without 3.5 Nm data: the Nightingale segments whose increment beyond 1 Nm they take (ASSUMPTION)
NIGHTINGALE_NEIGHBOURS = {"C0-C1": ["O-C2"], "C1-C2": ["O-C2"], "C2-C3": ["C4-C5"], "C3-C4": ["C4-C5"],
                          "C5-C6": ["C4-C5", "C6-C7"]}
COLUMNS = ["level", "upper", "lower", "side", "x_m", "y_m", "z_m", "normal_x", "normal_y", "normal_z", "gap_m",
           "mesh_contact_angle_deg", "reference_extension_deg", "engagement_angle_deg", "method"]


def rotation_y(angle_rad: float) -> np.ndarray:
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def closure(point: np.ndarray, normal: np.ndarray, centre: np.ndarray, extension_deg: float) -> float:
    """Approach [m] of ``point`` (on the upper body) towards the plane with ``normal`` (fixed on the
    lower body) when the upper body is rotated rigidly about ``centre`` by ``extension_deg`` (> 0 =
    extension): -n . ((R - I)(p - c)). The builder's contact measures the same quantity."""
    R = rotation_y(-np.radians(extension_deg))
    return float(-normal @ ((R - np.eye(3)) @ (point - centre)))


def inside(points: np.ndarray, mesh_points: np.ndarray, tris: np.ndarray) -> np.ndarray:
    return np.abs(tg.winding_number(points, mesh_points, tris)) >= 0.5


def first_contact(upper: dict, lower: dict, centre: np.ndarray) -> dict:
    """Rigid extension of ``upper`` about ``centre`` until a posterior vertex enters ``lower``."""
    P, (Q, T) = upper["points"], (lower["points"], lower["tris"])
    at_rest = inside(P, Q, T)
    candidates = np.where(~at_rest & (P[:, 0] < centre[0] - POSTERIOR_MARGIN)
                          & (np.abs(P[:, 1]) <= POSTERIOR_HALF_WIDTH))[0]
    for k in range(1, int(round(MAX_ANGLE / ANGLE_STEP)) + 1):
        angle = k * ANGLE_STEP
        moved = (P[candidates] - centre) @ rotation_y(-np.radians(angle)).T + centre
        entering = inside(moved, Q, T)
        if entering.any():
            depth, _, feature = tg.closest_points(moved[entering], Q, T)
            j = int(np.argmax(depth))
            vertex = int(candidates[np.nonzero(entering)[0][j]])
            _, normals, _ = dg.triangle_geometry(Q, T)
            return {"angle_deg": angle, "vertex": vertex, "point": P[vertex].copy(),
                    "normal": normals[int(feature[j, 0])].copy(), "depth_m": float(depth[j]),
                    "candidates": int(len(candidates)), "inside_at_rest": int(at_rest.sum())}
    raise ValueError(f"no posterior contact within {MAX_ANGLE} deg of extension")


def rotation_centre(model, level: str) -> np.ndarray:
    """Centre of the rigid extension [m]: the articulation centre (joints.csv) at C0-C1 and C1-C2,
    the disc centre (spine_model.model.definition.disc_frame) below."""
    from spine_model.model.definition import disc_frame

    if level in ARTICULATIONS:
        return model.joint_centre(level)
    return disc_frame(model, *level.split("-"))[0]


def panjabi_extension(rom, level: str) -> float:
    """Panjabi 2001 extension [deg, > 0] at -1 N m of the level, from the table ``rom`` (PANJABI_ROM)."""
    row = rom[(rom["level"] == level) & (rom["direction"] == "flexion_extension")]
    if len(row) != 1:
        raise ValueError(f"{PANJABI_ROM}: no flexion_extension row for {level}")
    return float(-row["rotation_at_minus_1Nm_deg"].iloc[0])


def nightingale_extension(nightingale, segment: str, moment_Nm: float) -> float:
    """Nightingale 2007 mean extension [deg, > 0] of ``segment`` at -``moment_Nm`` (a step of the table)."""
    row = nightingale[(nightingale["segment"] == segment) & (nightingale["direction"] == "extension")
                      & np.isclose(nightingale["moment_Nm"], -moment_Nm)]
    if len(row) != 1:
        raise ValueError(f"{NIGHTINGALE}: no {segment} extension step at -{moment_Nm} Nm")
    return float(-row["mean_rotation_deg"].iloc[0])


def reference_extension(rom, nightingale, shares, level: str) -> tuple[float, str]:
    """Largest measured extension [deg, > 0] of the level (see the module text, step 5) and its source.

    ``nightingale``: the Nightingale 2007 table (NIGHTINGALE); ``shares``: the C0-C1 / C1-C2 shares
    of the O-C2 extension (spine_model.calibration.cervical.upper_cervical_shares(...)["extension"])."""
    source_level = "C6-C7" if level == "C7-T1" else level
    note = "" if source_level == level else " (no C7-T1 data: C6-C7 value)"
    peak = float(nightingale["moment_Nm"].abs().max())
    if source_level in set(nightingale["segment"]):
        return nightingale_extension(nightingale, source_level, peak), f"Nightingale 2007 extension at -{peak:g} Nm{note}"
    neighbours = NIGHTINGALE_NEIGHBOURS[source_level]
    increment = float(np.mean([nightingale_extension(nightingale, n, peak) - nightingale_extension(nightingale, n, 1.0)
                               for n in neighbours]))
    share = shares[source_level] if source_level in ARTICULATIONS else 1.0
    extension = panjabi_extension(rom, source_level) + share * increment
    what = (f"{share:.3f} x the O-C2" if source_level in ARTICULATIONS else "the " + " / ".join(neighbours) + " mean"
            if len(neighbours) > 1 else f"the {neighbours[0]}")
    return float(extension), (f"Panjabi 2001 extension at -1 Nm + {what} increment from -1 to -{peak:g} Nm of "
                       f"Nightingale 2007 (ASSUMPTION){note}")


def derive(shared: Path) -> dict:
    import pandas as pd

    from spine_model.model.parameters import resolve_model

    res = dg.derive(shared)
    meshes, origin = res["data"]["meshes"], res["origin_unshifted"]
    from spine_model.calibration.cervical import load_reference, upper_cervical_shares

    model = resolve_model({})
    rom = pd.read_csv(REPO / PANJABI_ROM)
    nightingale = pd.read_csv(REPO / NIGHTINGALE)
    shares = upper_cervical_shares(load_reference(REPO / PANJABI_CURVES))["extension"]
    rows, diagnostics = [], {}
    for level in LEVELS:
        up, lo = level.split("-")
        upper = {"points": meshes[up]["points"] - origin, "tris": meshes[up]["tris"]}
        lower = {"points": meshes[lo]["points"] - origin, "tris": meshes[lo]["tris"]}
        centre = rotation_centre(model, level)
        hit = first_contact(upper, lower, centre)
        reference_deg, reference_note = reference_extension(rom, nightingale, shares, level)
        engagement = max(hit["angle_deg"], reference_deg)
        point, normal = hit["point"], hit["normal"]
        if abs(point[1]) < MIDLINE_HALF_WIDTH:
            point, normal = point * [1.0, 0.0, 1.0], normal * [1.0, 0.0, 1.0]
            sites = [("centre", point, normal / np.linalg.norm(normal))]
        else:
            point = point * [1.0, np.sign(point[1]), 1.0]  # left-side copy (y > 0), then mirror
            normal = normal * [1.0, np.sign(hit["point"][1]), 1.0]
            sites = [("left", point, normal), ("right", point * [1, -1, 1], normal * [1, -1, 1])]
        governed = "mesh contact angle" if hit["angle_deg"] >= reference_deg else reference_note
        for side, p, n in sites:
            gap = closure(p, n, centre, engagement)
            rows.append([level, up, lo, side, *map(dg.fmt_length, p), *(f"{round(float(v), 7) + 0.0:.7f}" for v in n), dg.fmt_length(gap),
                         f"{hit['angle_deg']:.2f}", f"{reference_deg:.3f}", f"{engagement:.3f}",
                         f"first posterior vertex of {up} entering {lo} under rigid extension about the "
                         f"{'articulation' if level in ARTICULATIONS else 'disc'} centre; gap = closure at "
                         f"{engagement:.2f} deg ({governed})"])
        diagnostics[level] = {"centre_m": [round(float(v), 7) for v in centre],
                              "mesh_contact_angle_deg": hit["angle_deg"], "reference_extension_deg": reference_deg,
                              "engagement_angle_deg": engagement, "governed_by": governed,
                              "site_vertex_index": hit["vertex"], "site_depth_at_contact_step_m": round(hit["depth_m"], 7),
                              "candidate_vertices": hit["candidates"], "upper_vertices_inside_lower_at_rest": hit["inside_at_rest"]}
    return {"rows": rows, "diagnostics": diagnostics, "geometry": res}


def provenance(res: dict, shared: Path) -> dict:
    hdir = shared / dg.HYOID_REL
    return {
        "dataset": "cervical posterior bony contacts (spine_model/model/data/bony_contacts.csv)",
        "derived_by": "derivation/bony_contacts.py",
        "sources": {
            "hyoid_model": {"file": f"{dg.HYOID_REL}/{dg.OSIM_NAME}", "sha1": dg.sha1_file(hdir / dg.OSIM_NAME),
                            "commit": dg.source_commit(hdir / "README.md"),
                            "citation": "Mortensen et al. 2018, HYOID OpenSim neck model (vertebra meshes, pose)"},
            "panjabi2001": {"file": PANJABI_ROM, "sha1": dg.sha1_file(REPO / PANJABI_ROM),
                            "citation": "Panjabi et al. 2001, Spine 26(24):2692-2700 (digitised, SAFER HBM validation)"},
            "panjabi2001_curves": {"file": PANJABI_CURVES, "sha1": dg.sha1_file(REPO / PANJABI_CURVES),
                                   "use": "C0-C1 / C1-C2 shares of the O-C2 extension increment"},
            "nightingale2007": {"file": NIGHTINGALE, "sha1": dg.sha1_file(REPO / NIGHTINGALE),
                                "citation": "Nightingale et al. 2007, J Biomech 40(3):535-542 (digitised, SAFER HBM "
                                            "validation)"},
            "landmarks": "spine_model/model/data/landmarks.csv, joints.csv (derivation/geometry.py): centres of rotation",
        },
        "frame": "spine_model frame: x anterior, y left, z superior, origin at the T1 superior end-plate centre [m]",
        "method": __doc__.split("Method, per level (upper on lower)")[1].split("The contact law")[0].strip(),
        "parameters": {"posterior_margin_m": POSTERIOR_MARGIN, "posterior_half_width_m": POSTERIOR_HALF_WIDTH,
                       "angle_step_deg": ANGLE_STEP,
                       "max_angle_deg": MAX_ANGLE, "midline_half_width_m": MIDLINE_HALF_WIDTH},
        "per_level": res["diagnostics"],
        "caveats": [
            "The HYOID meshes are coarse (142 vertices per cervical vertebra): a site is a mesh vertex and the "
            "normal that of one triangle, so the contact location is known to a few millimetres.",
            "Levels whose meshes meet before the largest measured extension ("
            + ", ".join(lv for lv, d in res["diagnostics"].items() if d["governed_by"] != "mesh contact angle")
            + "): the gap there is set by the data (engagement at the measured angle), not by the mesh.",
            "The contact is a point on a plane fixed in the lower vertebra (like the facets): valid for the few "
            "millimetres of approach it is meant to stop, not for sliding across the bone.",
            "No data in shared/ give the stiffness of bone-on-bone contact: the facet law is reused (assumption).",
        ],
    }


def write_outputs(res: dict, shared: Path, out: Path) -> None:
    import yaml

    out.mkdir(parents=True, exist_ok=True)
    dg._write_csv(out / "bony_contacts.csv", COLUMNS, res["rows"])
    text = yaml.safe_dump(provenance(res, shared), sort_keys=False, allow_unicode=True, width=100)
    (out / "bony_contacts_provenance.yaml").write_text(text, encoding="utf-8")


def _print_rows(res: dict) -> None:
    for row in res["rows"]:
        print(*row[:14])


def main(argv=None) -> int:
    return run(__doc__, derive, write_outputs, _print_rows, argv)


if __name__ == "__main__":
    sys.exit(main())
