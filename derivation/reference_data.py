#!/usr/bin/env python
"""Derive the curated reference datasets in ``reference_data/`` from ``../shared``.

Usage::

    python -m derivation.reference_data [--shared PATH] [--out DIR]

Defaults: ``--shared <repo>/../shared``, ``--out <repo>/reference_data``.

One function per dataset (``derive_<dataset>``); each writes its CSV files and a
``provenance.yaml`` (citation, figure / table, how obtained, units, sign convention, licence,
source files with SHA-1, derivation script + function). The output is deterministic: fixed
column order, fixed float formatting, no time stamps, so a rerun is byte identical
(``tests/data/test_reference_data.py`` checks this).

Nothing here is typed in by hand: every number is read from a file in ``shared/`` (the raw
curves, the seed paper's text, ``notes/literature.md``) and then reformatted, resampled or fitted.
The verbatim quotes of the seed paper are matched against the seed text and the script stops
if one is not found.
"""
from __future__ import annotations

import argparse
import csv
import dataclasses
import hashlib
import io
import math
import re
import sys
from pathlib import Path

import numpy as np
import yaml
from scipy.optimize import minimize_scalar

from spine_model import REPO
from spine_model.io import atomic_write_text
from spine_model.laws.tissue import ligament_elastic_force

SCRIPT = "derivation/reference_data.py"

# Source locations, relative to shared/.
PANJABI_DIR = "reference_sources/saferhbm_validation/Panjabi-2001-cervical-spine/experiment_data"
MATTUCCI_DIR = "reference_sources/arcgen_nbdl15g_matlab/Mattucci_Ligament_Data"
LITERATURE = "notes/literature.md"
SEED = "seed/000_4ae7fde00765549f.txt"
SAFER_README = "reference_sources/saferhbm_validation/README.md"
ARCGEN_README = "reference_sources/arcgen_nbdl15g_matlab/README.md"

SEED_TITLE = "A multi-body model of the whole human spine for whiplash investigations"
SEED_CITATION = (
    f'"{SEED_TITLE}" (seed paper of this project, shared/{SEED}; model built in '
    "MSC.visualNastran 4D with Virtual Muscle 3.1.5, following the cervical multibody model of "
    "van Lopik and Acar). Authors, journal and year are not given in the seed text and are not "
    "stated here.")
PANJABI_CITATION = (
    "Panjabi MM, Crisco JJ, Vasavada A, Oda T, Cholewicki J, Nibu K, Shin E (2001) Mechanical "
    "properties of the human cervical spine as shown by three-dimensional load-displacement "
    "curves. Spine 26(24):2692-2700.")
MATTUCCI_CITATION = (
    "Mattucci SFE, Cronin DS (2015) A method to characterize average cervical spine ligament "
    "response based on raw data sets for implementation into injury biomechanics models. "
    "J Mech Behav Biomed Mater 41:251-260. doi:10.1016/j.jmbbm.2014.09.023")
MORONEY_CITATION = (
    "Moroney SP, Schultz AB, Miller JAA, Andersson GBJ (1988) Load-displacement properties of "
    "lower cervical spine motion segments. J Biomech 21(9):769-779.")
BMC_CITATION = (
    "BMC Musculoskeletal Disorders 2010, 11:151, Table 3 (a secondary compilation of cervical "
    "ligament finite-element input values; authors and title are not recorded in "
    "shared/notes/literature.md and are not stated here).")
CITATION_NOTE = (
    "Journal, volume and pages as in shared/ (source README / notes/literature.md); author list "
    "and title added from the bibliographic record of the paper, not present in shared/.")

LEVELS_CERVICAL = ["C0-C1", "C1-C2", "C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7"]
PANJABI_FILES = [  # (direction label, source file) in output order
    ("flexion_extension", "flexion-extension.csv"),
    ("lateral_bending", "lateral_bending.csv"),
    ("axial_rotation", "axial_rotation.csv"),
]
NEUTRAL_ZONE_MOMENT_NM = 0.05  # |M| below this = a zero-load point after unloading (neutral zone)

# Mattucci ligament types: (our label, source folder prefix, description)
MATTUCCI_TYPES = [
    ("ALL", "Ant_Long", "anterior longitudinal ligament"),
    ("PLL", "Post_Long", "posterior longitudinal ligament"),
    ("LF", "Liga_Flav", "ligamentum flavum"),
    ("ISL", "Interspinous", "interspinous ligament"),
    ("CL", "Capsular", "capsular ligament, one side (= the model's JC, joint capsule)"),
]
CORRIDOR_POINTS = 40
CORRIDOR_END_PERCENTILE = 10.0
TOE_CANDIDATES = 1000
SPECIMEN_DISPLACEMENT_DECIMALS = 4  # specimens.csv: as corridors.csv (displacement 4, force 3)
SPECIMEN_FORCE_DECIMALS = 3


# =============================================================================================
# helpers
# =============================================================================================
def sha1(path: Path) -> str:
    h = hashlib.sha1()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 16), b""):
            h.update(chunk)
    return h.hexdigest()


def fmt(x: float | None, decimals: int) -> str:
    """Fixed-point text of ``x``; '' for None / NaN; never '-0.000'."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return ""
    s = f"{float(x):.{decimals}f}"
    if float(s) == 0.0:
        s = f"{0.0:.{decimals}f}"
    return s


def write_csv(path: Path, header: list[str], rows: list[list[str]]) -> None:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n", quoting=csv.QUOTE_MINIMAL)
    w.writerow(header)
    for r in rows:
        if len(r) != len(header):
            raise ValueError(f"{path.name}: row {r} has {len(r)} fields, header has {len(header)}")
        w.writerow(r)
    atomic_write_text(path, buf.getvalue())


def write_yaml(path: Path, data: dict) -> None:
    text = yaml.safe_dump(data, sort_keys=False, allow_unicode=True, default_flow_style=False,
                          width=100)
    atomic_write_text(path, "# Generated by derivation/reference_data.py - do not edit by hand.\n"
                  + text)


def source_entry(shared: Path, rel: str) -> dict:
    return {"path": rel, "sha1": sha1(shared / rel)}


def derivation(function: str) -> dict:
    """The derivation keys of a provenance record (top level, so the report finds the script)."""
    return {"derivation_script": SCRIPT, "derivation_function": function,
            "derivation_command": "python -m derivation.reference_data --shared ../shared "
                                  "--out reference_data"}


def _norm_ws(text: str) -> str:
    return re.sub(r"\s+", " ", text).strip()


def _dash(text: str) -> str:
    """Level names in literature.md use an en dash (C1–C2); ours use a hyphen."""
    return text.replace("\u2013", "-")


# =============================================================================================
# Panjabi 2001: cervical segment flexibility (moment-rotation, +-1 Nm)
# =============================================================================================
def read_panjabi_csv(path: Path) -> dict[str, list[tuple[int, float, float]]]:
    """Read one SAFER Panjabi file: ``{level: [(point, M_Nm, R_deg), ...]}`` in source row order.

    Format: ';'-separated, optional UTF-8 BOM, header row 1 = level (C0C1 ...), twice per level;
    header row 2 = M;R; data rows follow, blank cells where a level has fewer points.
    """
    lines = path.read_text(encoding="utf-8-sig").splitlines()
    head1 = [c.strip() for c in lines[0].split(";")]
    head2 = [c.strip() for c in lines[1].split(";")]
    out: dict[str, list[tuple[int, float, float]]] = {}
    for j in range(0, len(head1), 2):
        raw = head1[j]
        if head1[j + 1] != raw or head2[j] != "M" or head2[j + 1] != "R":
            raise ValueError(f"{path}: unexpected header at column {j + 1}: {head1[j:j + 2]} {head2[j:j + 2]}")
        level = f"{raw[:2]}-{raw[2:]}"
        pts = []
        for i, line in enumerate(lines[2:], start=1):
            cells = line.split(";")
            if j + 1 >= len(cells) or cells[j].strip() == "":
                continue
            pts.append((i, float(cells[j]), float(cells[j + 1])))
        out[level] = pts
    if list(out) != LEVELS_CERVICAL:
        raise ValueError(f"{path}: levels {list(out)} != {LEVELS_CERVICAL}")
    return out


def rotation_at_moment(moments, rotations, target: float) -> float:
    """Rotation at ``target`` moment on one loading branch (points of one sign, no neutral zone).

    Linear interpolation between the branch's points sorted by moment; beyond the outermost point
    (the digitised +-1 Nm points lie between 0.99 and 1.04 Nm) linear extrapolation from the two
    outermost points.
    """
    m = np.asarray(moments, float)
    r = np.asarray(rotations, float)
    o = np.argsort(m)
    m, r = m[o], r[o]
    if target > m[-1]:
        return float(r[-1] + (r[-1] - r[-2]) / (m[-1] - m[-2]) * (target - m[-1]))
    if target < m[0]:
        return float(r[0] + (r[1] - r[0]) / (m[1] - m[0]) * (target - m[0]))
    return float(np.interp(target, m, r))


def panjabi_rom_table(rows: list[dict]) -> list[dict]:
    """ROM at +-1 Nm per level and direction from the tidy (rounded) flexibility rows."""
    out = []
    for direction, _ in PANJABI_FILES:
        for level in LEVELS_CERVICAL:
            pts = [r for r in rows if r["level"] == level and r["direction"] == direction
                   and not r["neutral_zone"]]
            pos = [(r["moment_Nm"], r["rotation_deg"]) for r in pts if r["moment_Nm"] > 0]
            neg = [(r["moment_Nm"], r["rotation_deg"]) for r in pts if r["moment_Nm"] < 0]
            rp = rotation_at_moment(*zip(*pos), 1.0)
            rn = rotation_at_moment(*zip(*neg), -1.0)
            out.append({"level": level, "direction": direction, "plus": rp, "minus": rn,
                        "rom": rp - rn})
    return out


def panjabi_tidy_rows(shared: Path) -> list[dict]:
    """All Panjabi points as tidy rows, values rounded as written (1e-4 Nm, 1e-4 deg)."""
    rows = []
    for direction, fname in PANJABI_FILES:
        data = read_panjabi_csv(shared / PANJABI_DIR / fname)
        for level in LEVELS_CERVICAL:
            for point, m, r in data[level]:
                rows.append({"level": level, "direction": direction, "point": point,
                             "moment_Nm": float(fmt(m, 4)), "rotation_deg": float(fmt(r, 4)),
                             "neutral_zone": abs(m) < NEUTRAL_ZONE_MOMENT_NM})
    return rows


ROM_AGREEMENT_DEG = 0.5


def panjabi_cross_check(shared: Path, rom: list[dict] | None = None) -> list[str]:
    """Compare the digitised curves at +-1 Nm with the abstract values (computed sentences)."""
    if rom is None:
        rom = panjabi_rom_table(panjabi_tidy_rows(shared))
    ab = {v["finding"]: float(v["value"]) for v in read_panjabi_abstract(shared)}
    get = {(x["level"], x["direction"]): x for x in rom}

    def verdict(model, stated):
        diff = model - stated
        ok = abs(diff) <= ROM_AGREEMENT_DEG
        return (f"difference {fmt(diff, 2)} deg: " + ("agrees" if ok else "does NOT agree")
                + f" within {ROM_AGREEMENT_DEG} deg")

    c12f = get[("C1-C2", "flexion_extension")]["plus"]
    c01e = -get[("C0-C1", "flexion_extension")]["minus"]
    c12a = get[("C1-C2", "axial_rotation")]
    lb_mean = float(np.mean([get[(lv, "lateral_bending")]["rom"] for lv in LEVELS_CERVICAL]))
    largest_f = max(LEVELS_CERVICAL, key=lambda lv: get[(lv, "flexion_extension")]["plus"])
    largest_e = min(LEVELS_CERVICAL, key=lambda lv: get[(lv, "flexion_extension")]["minus"])
    return [
        f"Largest flexion at +1 Nm is at {largest_f} (abstract: C1-C2); largest extension at -1 Nm is "
        f"at {largest_e} (abstract: C0-C1).",
        f"C1-C2 flexion at +1 Nm (one side) {fmt(c12f, 2)} deg vs abstract {ab['largest_flexion']:g} deg, "
        + verdict(c12f, ab["largest_flexion"]) + ".",
        f"C0-C1 extension at -1 Nm (one side) {fmt(c01e, 2)} deg vs abstract "
        f"{ab['largest_extension']:g} deg, " + verdict(c01e, ab["largest_extension"]) + ".",
        f"C1-C2 axial rotation: left (+1 Nm) {fmt(c12a['plus'], 2)} deg, right (-1 Nm) "
        f"{fmt(-c12a['minus'], 2)} deg, both sides {fmt(c12a['rom'], 2)} deg vs abstract "
        f"{ab['axial_rotation']:g} deg; only the both-sides ROM is of that size, "
        + verdict(c12a["rom"], ab["axial_rotation"]) + " (the curves are average curves digitised "
        "from figures; how the abstract value was averaged is not known here).",
        f"Lateral bending ROM (both sides) averaged over the 7 levels C0-C1..C6-C7 {fmt(lb_mean, 2)} deg "
        f"vs abstract mean {ab['mean_lateral_bending_rom']:g} deg, "
        + verdict(lb_mean, ab["mean_lateral_bending_rom"]) + ".",
    ]


def derive_panjabi2001_cervical_flexibility(shared: Path, out: Path) -> None:
    d = out / "panjabi2001_cervical_flexibility"
    rows = panjabi_tidy_rows(shared)
    write_csv(d / "flexibility.csv",
              ["level", "direction", "point", "moment_Nm", "rotation_deg", "neutral_zone"],
              [[r["level"], r["direction"], str(r["point"]), fmt(r["moment_Nm"], 4),
                fmt(r["rotation_deg"], 4), "true" if r["neutral_zone"] else "false"] for r in rows])

    rom = panjabi_rom_table(rows)
    write_csv(d / "rom_1Nm.csv",
              ["level", "direction", "rotation_at_plus_1Nm_deg", "rotation_at_minus_1Nm_deg",
               "rom_deg"],
              [[x["level"], x["direction"], fmt(x["plus"], 3), fmt(x["minus"], 3), fmt(x["rom"], 3)]
               for x in rom])

    cross = panjabi_cross_check(shared, rom)

    nz_note = (f"neutral_zone = true where |M| < {NEUTRAL_ZONE_MOMENT_NM} Nm: the zero-load rotations "
               "reached after unloading from +1 Nm (positive rotation) and from -1 Nm (negative); "
               "their difference is the neutral zone. C1-C2 axial rotation has a third zero-load "
               "point (source row 5, about 0.24 deg) between the two.")
    prov = {
        "dataset": "panjabi2001_cervical_flexibility",
        "description": "Moment-rotation points of the upper (C0-C1, C1-C2) and lower (C2-C3..C6-C7) "
                       "cervical motion segments under pure moments up to +-1 Nm, average curves.",
        "citation": PANJABI_CITATION,
        "citation_note": CITATION_NOTE,
        "figure_table": "The per-level moment-rotation (load-displacement) curves of the paper; the "
                        "figure numbers are not recorded in the SAFER catalogue README.",
        "obtained": "digitised: average (unnormalised) curves digitised from the paper's figures by "
                    "the SAFER HBM team (WebPlotDigitizer), saferhbm/validation commit "
                    "c8d9b769dde7121fdfb40a0823663146a59249b4; reformatted here (tidy long table, "
                    "rounded to 1e-4) without resampling. rom_1Nm.csv is derived (interpolation).",
        "units": {"moment_Nm": "Nm", "rotation_deg": "degree", "point": "1-based data row of the "
                  "level's column pair in the source file", "rom_deg": "degree"},
        "sign_convention": {
            "source": "Panjabi 2001 / SAFER: flexion, left lateral bending and left axial rotation "
                      "positive (moment and rotation share the sign); Panjabi's frame +x left, "
                      "+y superior, +z anterior.",
            "kept": "the source signs are kept unchanged in flexibility.csv and rom_1Nm.csv.",
            "project_frame": "spine_model frame x anterior, y left, z superior. flexion_extension: "
                             "+rotation about y = flexion, so project rot_y = +rotation_deg. "
                             "lateral_bending: +rotation about x = RIGHT lateral bending, so project "
                             "rot_x = -rotation_deg (and M_x = -moment_Nm). axial_rotation: +rotation "
                             "about z = LEFT axial rotation, so project rot_z = +rotation_deg.",
        },
        "licence": "Apache-2.0 (saferhbm/validation repository, LICENSE in "
                   "shared/reference_sources/saferhbm_validation/); the underlying measurements are "
                   "published in Panjabi et al. 2001.",
        "source_files": [source_entry(shared, f"{PANJABI_DIR}/{f}") for _, f in PANJABI_FILES]
                        + [source_entry(shared, SAFER_README)],
        **derivation("derive_panjabi2001_cervical_flexibility"),
        "files": {
            "flexibility.csv": "level,direction,point,moment_Nm,rotation_deg,neutral_zone; one row per "
                               "digitised point in source row order (from +1 Nm through the neutral "
                               "zone to -1 Nm). " + nz_note,
            "rom_1Nm.csv": "level,direction,rotation_at_plus_1Nm_deg,rotation_at_minus_1Nm_deg,rom_deg: "
                           "rotation at +1 / -1 Nm on each loading branch (the points of one moment "
                           "sign, neutral zone excluded), linear interpolation, or linear "
                           "extrapolation from the two outermost points where the outermost "
                           "digitised moment is below 1 Nm (at most 1.2 % short); rom_deg = plus - minus "
                           "(both sides).",
        },
        "cross_check_with_abstract": cross,
        "notes": [
            "Loads: pure moments, 0.33, 0.66, 1.0 Nm in each direction (as digitised, about 0.33 Nm "
            "steps).",
            "Thoracic and lumbar segment data of the SAFER catalogue are not part of this dataset.",
        ],
    }
    write_yaml(d / "provenance.yaml", prov)


# =============================================================================================
# Panjabi 2001 abstract values and Moroney 1988 loads (from notes/literature.md)
# =============================================================================================
def _literature_row(text: str, first_cell: str) -> list[str]:
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.strip().startswith("|") and cells and cells[0] == first_cell:
            return cells
    raise ValueError(f"{LITERATURE}: no table row starting with '{first_cell}'")


def _attributed_literature_row(shared: Path, first_cell: str, author: str) -> list[str]:
    """The literature.md table row starting with ``first_cell``; its source cell must name ``author``."""
    cells = _literature_row((shared / LITERATURE).read_text(encoding="utf-8"), first_cell)
    if author not in cells[2]:
        raise ValueError(f"{LITERATURE}: row '{first_cell}' is not attributed to {author}: {cells[2]}")
    return cells


def read_panjabi_abstract(shared: Path) -> list[dict]:
    text = (shared / LITERATURE).read_text(encoding="utf-8")
    spec = [  # (row label in literature.md, finding id, direction)
        ("largest flexion", "largest_flexion", "flexion"),
        ("largest extension", "largest_extension", "extension"),
        ("axial rotation", "axial_rotation", "axial_rotation"),
        ("mean lateral bending ROM", "mean_lateral_bending_rom", "lateral_bending"),
    ]
    out = []
    for label, fid, direction in spec:
        cells = _literature_row(text, label)
        m = re.search(r"(\d+(?:\.\d+)?)\u00b0", cells[1])
        if not m:
            raise ValueError(f"{LITERATURE}: no degree value in row '{label}': {cells[1]}")
        lv = re.search(r"C\d\u2013C\d", cells[1])
        src = cells[2]
        if src == "same" and out:
            src = out[-1]["source_as_listed"]
        if "Panjabi" not in src:
            raise ValueError(f"{LITERATURE}: row '{label}' is not attributed to Panjabi 2001: {src}")
        out.append({"finding": fid, "level": _dash(lv.group(0)) if lv else "C0-C1..C6-C7 (mean)",
                    "direction": direction, "value": m.group(1), "cell": cells[1],
                    "source_as_listed": src})
    return out


def derive_panjabi2001_abstract(shared: Path, out: Path) -> None:
    d = out / "panjabi2001_abstract"
    vals = read_panjabi_abstract(shared)
    obtained = "stated in abstract, read from shared/notes/literature.md"
    write_csv(d / "values.csv",
              ["finding", "level", "direction", "value", "unit", "as_listed", "obtained", "source"],
              [[v["finding"], v["level"], v["direction"], v["value"], "deg", v["cell"], obtained,
                "Panjabi et al. 2001, Spine 26(24):2692-2700 (abstract)"] for v in vals])
    prov = {
        "dataset": "panjabi2001_abstract",
        "description": "Range-of-motion values stated in the abstract of Panjabi et al. 2001 "
                       "(cervical segments, pure moments +-1 Nm).",
        "citation": PANJABI_CITATION,
        "citation_note": CITATION_NOTE,
        "figure_table": "abstract",
        "obtained": obtained + " (value as stated; not measured or digitised here).",
        "units": {"value": "degree"},
        "sign_convention": "magnitudes as stated: flexion, extension and axial rotation values are "
                           "rotation magnitudes; the abstract (as listed) does not say whether the "
                           "axial value is one side or both; mean_lateral_bending_rom is a mean over "
                           "levels.",
        "cross_check_with_digitised_curves": panjabi_cross_check(shared),
        "licence": "facts stated in a published abstract (no licence needed for the numbers); "
                   "shared/notes/literature.md is project notes.",
        "source_files": [source_entry(shared, LITERATURE)]
                        + [source_entry(shared, f"{PANJABI_DIR}/{f}") for _, f in PANJABI_FILES],
        "source_files_note": "values.csv is read from notes/literature.md only; the Panjabi curve files "
                             "are read for cross_check_with_digitised_curves.",
        **derivation("derive_panjabi2001_abstract"),
        "files": {"values.csv": "finding,level,direction,value,unit,as_listed,obtained,source; "
                                "as_listed = the cell of literature.md the value was read from."},
    }
    write_yaml(d / "provenance.yaml", prov)


def derive_moroney1988_segment_loads(shared: Path, out: Path) -> None:
    d = out / "moroney1988_segment_loads"
    cells = _attributed_literature_row(shared, "lower cervical motion segments", "Moroney")
    found = []
    for load, pattern, unit in [("compression_force", r"(\d+(?:\.\d+)?) N compression", "N"),
                                ("shear_force", r"(\d+(?:\.\d+)?) N shear", "N"),
                                ("moment", r"(\d+(?:\.\d+)?) Nm", "Nm")]:
        m = re.search(pattern, cells[1])
        if not m:
            raise ValueError(f"{LITERATURE}: '{pattern}' not found in '{cells[1]}'")
        found.append((load, m.group(1), unit))
    src = "Moroney et al. 1988, J Biomech 21(9):769-779 (abstract), read from shared/notes/literature.md"
    write_csv(d / "loads.csv", ["load", "value", "unit", "source"],
              [[lo, v, u, src] for lo, v, u in found])
    prov = {
        "dataset": "moroney1988_segment_loads",
        "description": "Maximum loads applied to lower cervical motion segments in Moroney et al. 1988, "
                       "used to size the motion-segment force / moment load cases.",
        "citation": MORONEY_CITATION,
        "citation_note": CITATION_NOTE,
        "figure_table": "abstract",
        "obtained": "stated in abstract, read from shared/notes/literature.md (row 'lower cervical "
                    f"motion segments': '{cells[1]}')",
        "units": {"compression_force": "N", "shear_force": "N", "moment": "Nm"},
        "sign_convention": "magnitudes (loads 'up to' these values); directions are not part of "
                           "the statement.",
        "licence": "facts stated in a published abstract; shared/notes/literature.md is project notes.",
        "source_files": [source_entry(shared, LITERATURE)],
        **derivation("derive_moroney1988_segment_loads"),
        "files": {"loads.csv": "load,value,unit,source; value as stated (text, not reformatted)."},
        "notes": ["The same abstract (as listed) says removing the posterior elements cuts stiffness "
                  "by up to 50 %; not tabulated here (not a load)."],
    }
    write_yaml(d / "provenance.yaml", prov)


def derive_yale_benchtop_peaks(shared: Path, out: Path) -> None:
    """Published peak loads of the Yale bench-top whiplash model (abstracts listed in literature.md)."""
    d = out / "yale_benchtop_peaks"
    text = (shared / LITERATURE).read_text(encoding="utf-8")
    spec = [  # (row label, quantity, regex on the value cell, unit, location)
        ("highest axial tension peak", "axial_tension_peak", r"(\d+(?:\.\d+)?) N at the head", "N", "head (upper neck)"),
        ("axial compression peaks", "axial_compression_peak", r"up to (\d+(?:\.\d+)?) N at C5", "N", "C5"),
        ("highest posterior shear peak", "posterior_shear_peak", r"(\d+(?:\.\d+)?) N at T1", "N", "T1"),
        ("peak extension moment, lower cervical spine", "extension_moment_peak", r"(\d+(?:\.\d+)?) Nm at C7",
         "Nm", "C7-T1"),
        ("peak facet compression", "facet_compression_peak", r"(\d+(?:\.\d+)?) mm at C4", "mm", "C4-C5"),
    ]
    rows = []
    # the Ivancic 2006 rows say "same": their source is the row that opens that block
    same_source = _literature_row(text, "T1 accelerations used (later papers)")[2]
    for label, quantity, pattern, unit, location in spec:
        cells = _literature_row(text, label)
        match = re.search(pattern, cells[1])
        if not match:
            raise ValueError(f"{LITERATURE}: '{pattern}' not found in row '{label}': '{cells[1]}'")
        source = cells[2]
        if source == "same":
            source = same_source
        else:
            same_source = source
        condition = "T1 peaks 3.5-8 g (highest over the pulses)" if "Ivancic" in source else "5 g T1"
        rows.append([quantity, match.group(1), unit, location, condition,
                     f"{source}, read from shared/notes/literature.md"])
    write_csv(d / "peaks.csv", ["quantity", "value", "unit", "location", "condition", "source"], rows)
    prov = {
        "dataset": "yale_benchtop_peaks",
        "description": "Peak loads and facet compression measured in the Yale bench-top whiplash model "
                       "(Panjabi group), stated in the abstracts listed in notes/literature.md. The set-up "
                       "differs from the paper's simulations (other pulses; the source papers' models), so the "
                       "comparison is indicative only.",
        "citation": ["Ivancic PC, Panjabi MM, Ito S (2006) Traffic Inj Prev 7(4):389-399",
                     "Pearson AM, et al. (2004) Spine 29(4):390-397"],
        "citation_note": CITATION_NOTE,
        "figure_table": "abstracts",
        "obtained": "stated in the abstracts, read from shared/notes/literature.md",
        "units": {"N": "force", "Nm": "moment", "mm": "facet compression"},
        "sign_convention": "magnitudes of peaks",
        "licence": "facts stated in published abstracts; shared/notes/literature.md is project notes.",
        "source_files": [source_entry(shared, LITERATURE)],
        **derivation("derive_yale_benchtop_peaks"),
        "files": {"peaks.csv": "quantity,value,unit,location,condition,source"},
    }
    write_yaml(d / "provenance.yaml", prov)


def derive_ivancic2008_capsular_laxity(shared: Path, out: Path) -> None:
    """Capsular ligament elongation at 5 N per level (control spines), Ivancic et al. 2008 Table 2."""
    d = out / "ivancic2008_capsular_laxity"
    cells = _attributed_literature_row(shared, "capsular ligament elongation at 5 N, control spines (mm, SD)",
                                       "Ivancic")
    rows = []
    for m in re.finditer(r"C(\d)/([CT]?)(\d) (\d+(?:\.\d+)?) \((\d+(?:\.\d+)?)\)", cells[1]):
        upper, lower_prefix, lower, mean, sd = m.groups()
        level = f"C{upper}-{lower_prefix or 'C'}{lower}"
        rows.append([level, mean, sd, "Ivancic et al. 2008, Clin Biomech 23:159-165, Table 2 (control spines), "
                     "read from shared/notes/literature.md"])
    if len(rows) != 6:
        raise ValueError(f"{LITERATURE}: expected 6 levels C2/3..C7/T1 in '{cells[1]}', found {len(rows)}")
    write_csv(d / "elongation_at_5N.csv", ["level", "elongation_mean_mm", "elongation_sd_mm", "source"], rows)
    prov = {
        "dataset": "ivancic2008_capsular_laxity",
        "description": "Capsular ligament elongation needed to reach 5 N (laxity) per level, control "
                       "(non-whiplash) spines; used to set the capsule slack of the model.",
        "citation": "Ivancic PC, et al. (2008) Clin Biomech 23:159-165",
        "citation_note": CITATION_NOTE,
        "figure_table": "Table 2",
        "obtained": f"stated in the paper's table, read from shared/notes/literature.md ('{cells[1]}')",
        "units": {"elongation_mean_mm": "mm", "elongation_sd_mm": "mm"},
        "sign_convention": "elongation beyond the neutral length, positive",
        "licence": "facts stated in a published table; shared/notes/literature.md is project notes.",
        "source_files": [source_entry(shared, LITERATURE)],
        **derivation("derive_ivancic2008_capsular_laxity"),
        "files": {"elongation_at_5N.csv": "level,elongation_mean_mm,elongation_sd_mm,source"},
    }
    write_yaml(d / "provenance.yaml", prov)


# =============================================================================================
# Mattucci & Cronin 2015: cervical ligament force-displacement curves
# =============================================================================================
_SPEC_RE = re.compile(r"^(?P<spec>[A-Z0-9]+)_(?:(?P<side>[AB])_)?(?P<level>C\d-[CT]\d)(?:csv)?"
                      r"(?P<x>_\(x\))?\.csv$")


def _mattucci_files(shared: Path, prefix: str, kind: str) -> list[Path]:
    return sorted((shared / MATTUCCI_DIR / f"{prefix}_Quasi_{kind}").glob("*.csv"))


def _parse_name(name: str) -> dict:
    m = _SPEC_RE.match(name)
    if not m:
        raise ValueError(f"unexpected Mattucci file name: {name}")
    return {"specimen": m.group("spec"), "side": m.group("side") or "",
            "level": m.group("level"), "excluded": bool(m.group("x"))}


def _load_curve(path: Path) -> np.ndarray:
    a = np.loadtxt(path, delimiter=",", ndmin=2)
    if a.shape[1] != 2 or a.shape[0] < 5 or not np.all(np.isfinite(a)):
        raise ValueError(f"{path}: expected >= 5 rows of 2 finite numbers, got shape {a.shape}")
    return a


def _as_function(curve: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Curve as force(displacement): stable sort by displacement, mean force at repeated values.

    The recorded displacement is not strictly increasing everywhere (jitter of up to 0.09 mm,
    mostly near damage onset); sorting treats those points as a scatter of F over d.
    """
    o = np.argsort(curve[:, 0], kind="stable")
    d, f = curve[o, 0], curve[o, 1]
    u, inv = np.unique(d, return_inverse=True)
    return u, np.bincount(inv, weights=f) / np.bincount(inv)


def law_force_N(d_mm: np.ndarray, stiffness_N_per_mm: float, toe_mm: float) -> np.ndarray:
    """spine_model.laws.tissue.ligament_elastic_force in mm / N / N/mm (the law itself is SI)."""
    return np.array([ligament_elastic_force(float(x) * 1e-3, stiffness_N_per_mm * 1e3, toe_mm * 1e-3)
                     for x in np.asarray(d_mm, float)])


def _law_force_vectorised(d_mm: np.ndarray, stiffness_N_per_mm: float, toe_mm: float) -> np.ndarray:
    """Array form of the same law, only for the pooled-fit diagnostic (checked against the real one)."""
    d = np.asarray(d_mm, float)
    safe = np.where(d < toe_mm, d, toe_mm)
    return np.where(d <= 0.0, 0.0, np.where(d < toe_mm, stiffness_N_per_mm * safe * safe / (2.0 * toe_mm),
                                            stiffness_N_per_mm * (d - 0.5 * toe_mm)))


def fit_ligament_law(d_mm: np.ndarray, f_N: np.ndarray, law=None) -> tuple[float, float, float]:
    """Least-squares fit of (stiffness [N/mm], toe [mm]) of the project law to F(d).

    The law is linear in the stiffness for a fixed toe, so the stiffness is eliminated in closed
    form (variable projection) and the residual is minimised over the toe alone: a grid of
    TOE_CANDIDATES values in (0, max d] followed by a bounded Brent refinement around the best
    grid value. Deterministic, no start values. Returns (stiffness, toe, rmse [N]).
    """
    law = law_force_N if law is None else law
    d_mm = np.asarray(d_mm, float)
    f_N = np.asarray(f_N, float)
    d_end = float(d_mm.max())

    def k_and_sse(toe):
        phi = law(d_mm, 1.0, toe)
        k = float(phi @ f_N / (phi @ phi))
        res = k * phi - f_N
        return k, float(res @ res)

    grid = np.linspace(d_end / TOE_CANDIDATES, d_end, TOE_CANDIDATES)
    sse = np.array([k_and_sse(t)[1] for t in grid])
    i = int(np.argmin(sse))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
    r = minimize_scalar(lambda t: k_and_sse(t)[1], bounds=(lo, hi), method="bounded",
                        options={"xatol": 1e-9})
    toe = float(r.x) if r.fun < sse[i] else float(grid[i])
    k, s = k_and_sse(toe)
    return k, toe, math.sqrt(s / len(d_mm))


def read_bmc_compilation(shared: Path) -> dict[str, dict[str, str]]:
    """The BMC 2010 Table 3 values as listed in literature.md: {ligament: {key: value text}}."""
    text = (shared / LITERATURE).read_text(encoding="utf-8")
    lines = text.splitlines()
    start = next((i for i, ln in enumerate(lines) if "BMC Musculoskelet Disord 2010, 11:151, Table 3" in ln),
                 None)
    if start is None:
        raise ValueError(f"{LITERATURE}: BMC 2010 compilation not found")
    table = []
    for ln in lines[start + 1:]:
        if ln.strip().startswith("|"):
            table.append([c.strip() for c in ln.strip().strip("|").split("|")])
        elif table:
            break
    header = table[0][1:]
    keys = {"E small strain (MPa)": "e_small_MPa", "transition strain (%)": "transition_strain_pct",
            "E large strain (MPa)": "e_large_MPa", "cross-section (mm\u00b2)": "area_mm2",
            "length (mm)": "length_mm", "failure load (N)": "failure_load_N"}
    out: dict[str, dict[str, str]] = {lig: {} for lig in header}
    for row in table[2:]:
        if row[0] not in keys:
            raise ValueError(f"{LITERATURE}: unexpected row in BMC table: {row[0]}")
        for lig, v in zip(header, row[1:]):
            float(v)  # must be a number
            out[lig][keys[row[0]]] = v
    for lig, vals in out.items():
        if set(vals) != set(keys.values()):
            raise ValueError(f"{LITERATURE}: BMC table incomplete for {lig}: {sorted(vals)}")
    return out


def bilinear_to_law(e_small_MPa: float, eps_t: float, e_large_MPa: float, area_mm2: float,
                    length_mm: float) -> dict[str, float]:
    """Map a bilinear stress-strain ligament (E_small to eps_t, then E_large) onto the project law.

    stiffness k = E_large A / L; toe chosen so that the law's linear branch k (d - toe/2)
    coincides with the bilinear large-strain branch A [E_small eps_t + E_large (d/L - eps_t)]:
    toe = 2 d_t (1 - E_small / E_large), d_t = eps_t L. When toe <= d_t (E_small >= E_large / 2)
    this is the same as requiring the law's force at d_t to equal the bilinear force
    E_small A eps_t. Units: MPa = N/mm^2, mm^2, mm -> N/mm, mm.
    """
    k = e_large_MPa * area_mm2 / length_mm
    d_t = eps_t * length_mm
    toe = 2.0 * d_t * (1.0 - e_small_MPa / e_large_MPa)
    return {"stiffness": k, "toe": toe, "d_t": d_t, "force_at_d_t": e_small_MPa * area_mm2 * eps_t}


def derive_mattucci2015_ligaments(shared: Path, out: Path) -> None:
    d = out / "mattucci2015_ligaments"
    corridor_rows, law_rows, fail_rows, specimen_rows = [], [], [], []
    used_files, excluded, specimen_counts, notes_join, truncation = [], [], {}, [], {}
    diagnostics: dict[str, dict] = {}
    medians: dict[str, list[str]] = {}
    for lig, prefix, _ in MATTUCCI_TYPES:
        nf_files = _mattucci_files(shared, prefix, "No_Failure")
        full_files = _mattucci_files(shared, prefix, "Full_Curves")
        if [p.name for p in nf_files] != [p.name for p in full_files]:
            raise ValueError(f"{prefix}: No_Failure and Full_Curves file lists differ")
        curves, same_end, back_steps = [], 0, []
        for nf, full in zip(nf_files, full_files):
            meta = _parse_name(nf.name)
            if meta["excluded"]:
                excluded.append(f"{MATTUCCI_DIR}/{nf.parent.name}/{nf.name}")
                excluded.append(f"{MATTUCCI_DIR}/{full.parent.name}/{full.name}")
                continue
            a = _load_curve(nf)
            b = _load_curve(full)
            if b[0, 0] > 0.0:
                # Full curve holds only the part after the No_Failure curve: join the two.
                if not np.isclose(b[0, 0], a[-1, 0]):
                    raise ValueError(f"{full}: starts at {b[0, 0]} mm, not at the No_Failure end")
                notes_join.append(f"{full.parent.name}/{full.name} starts at {b[0, 0]} mm, where "
                                  f"{nf.parent.name}/{nf.name} ends; the two were joined (No_Failure "
                                  "then Full) to find the maximum force.")
                b = np.vstack([a, b])
            i = int(np.argmax(b[:, 1]))
            same_end += int(np.isclose(b[i, 0], a[-1, 0]) and np.isclose(b[i, 1], a[-1, 1]))
            curves.append(a)
            back_steps.append(float(-min(0.0, np.diff(a[:, 0]).min())))
            fail_rows.append([lig, meta["specimen"], meta["side"], meta["level"],
                              f"{nf.parent.name}/{nf.name}", fmt(a[:, 0].max(), 3),
                              fmt(a[-1, 0], 3), fmt(a[-1, 1], 2), fmt(b[i, 0], 3), fmt(b[i, 1], 2)])
            # the No_Failure curve as recorded (order kept, no resampling), rounded like corridors.csv
            specimen_rows += [[lig, meta["specimen"], meta["side"], meta["level"], str(j + 1),
                               fmt(x, SPECIMEN_DISPLACEMENT_DECIMALS), fmt(f, SPECIMEN_FORCE_DECIMALS)]
                              for j, (x, f) in enumerate(a)]
            used_files += [f"{MATTUCCI_DIR}/{nf.parent.name}/{nf.name}",
                           f"{MATTUCCI_DIR}/{full.parent.name}/{full.name}"]
        specimen_counts[lig] = len(curves)
        truncation[lig] = same_end

        # corridor: common grid 0 .. 10th percentile of the specimens' max no-failure displacement
        dmax = np.array([c[:, 0].max() for c in curves])
        d_end = float(np.percentile(dmax, CORRIDOR_END_PERCENTILE))
        grid = np.linspace(0.0, d_end, CORRIDOR_POINTS)
        forces = np.full((len(curves), grid.size), np.nan)
        for j, c in enumerate(curves):
            u, f = _as_function(c)
            inside = grid <= u[-1]
            forces[j, inside] = np.interp(grid[inside], u, f)
        n = np.sum(np.isfinite(forces), axis=0)
        mean = np.nanmean(forces, axis=0)
        sd = np.array([np.std(col[np.isfinite(col)], ddof=1) if np.isfinite(col).sum() > 1 else np.nan
                       for col in forces.T])
        for x, m, s, k in zip(grid, mean, sd, n):
            corridor_rows.append([lig, fmt(x, 4), fmt(m, 3), fmt(s, 3), str(int(k))])

        k_fit, toe_fit, rmse = fit_ligament_law(grid, mean)
        fails = np.array([[float(r[8]), float(r[9])] for r in fail_rows if r[0] == lig])
        pooled_d = np.concatenate([c[:, 0] for c in curves])
        pooled_f = np.concatenate([c[:, 1] for c in curves])
        pk, pt, prmse = fit_ligament_law(pooled_d, pooled_f, law=_law_force_vectorised)
        if not np.allclose(_law_force_vectorised(pooled_d, pk, pt), law_force_N(pooled_d, pk, pt)):
            raise AssertionError("vectorised law differs from spine_model.laws.tissue.ligament_elastic_force")
        fail_d_med = float(np.median(fails[:, 0]))
        medians[lig] = [fmt(fail_d_med, 4),
                        fmt(float(np.median([float(r[6]) for r in fail_rows if r[0] == lig])), 4),
                        fmt(float(np.median(dmax)), 4)]
        fail_f_med = float(np.median(fails[:, 1]))
        diagnostics[lig] = {
            "specimens": len(curves),
            "points_per_specimen_min_max": [int(min(len(c) for c in curves)),
                                            int(max(len(c) for c in curves))],
            "largest_backward_displacement_step_mm": float(fmt(max(back_steps), 3)),
            "lowest_force_N": float(fmt(min(float(c[:, 1].min()) for c in curves), 2)),
            "max_nofailure_displacement_min_median_max_mm": [float(fmt(dmax.min(), 3)),
                                                             float(fmt(np.median(dmax), 3)),
                                                             float(fmt(dmax.max(), 3))],
            "corridor_end_mm": float(fmt(d_end, 4)),
            "mean_force_drops_where_a_specimen_drops_out_N": [
                float(fmt(x, 3)) for x, same in zip(np.diff(mean), n[1:] == n[:-1]) if not same and x < 0],
            "corridor_fit": {"stiffness_N_per_mm": float(fmt(k_fit, 3)), "toe_mm": float(fmt(toe_fit, 4)),
                             "rmse_N": float(fmt(rmse, 3))},
            "pooled_points_fit_not_used": {"points": int(pooled_d.size),
                                           "stiffness_N_per_mm": float(fmt(pk, 3)),
                                           "toe_mm": float(fmt(pt, 4)), "rmse_N": float(fmt(prmse, 3)),
                                           "rmse_vs_corridor_mean_N": float(fmt(math.sqrt(np.mean(
                                               (law_force_N(grid, pk, pt) - mean) ** 2)), 3))},
            "law_at_failure": {"failure_elongation_mm": float(fmt(fail_d_med, 3)),
                               "law_force_N": float(fmt(float(law_force_N([fail_d_med], k_fit, toe_fit)[0]), 2)),
                               "median_failure_force_N": float(fmt(fail_f_med, 2))},
        }
        law_rows.append([lig, fmt(k_fit, 3), fmt(toe_fit, 4), fmt(fail_d_med, 4),
                         fmt(fail_f_med, 3), str(len(curves)), fmt(rmse, 3),
                         "Mattucci & Cronin 2015 quasi-static specimens (ARCGen data): law fitted to "
                         "the mean corridor; failure = median over specimens of the Full-curve "
                         "maximum-force point"])

    # SSL and the literature compilation (secondary source)
    bmc = read_bmc_compilation(shared)
    comp_rows = []
    bmc_src = "secondary: BMC Musculoskelet Disord 2010 11:151 Table 3, via shared/notes/literature.md"
    for lig in ["ALL", "PLL", "LF", "ISL", "SSL"]:
        v = bmc[lig]
        mp = bilinear_to_law(float(v["e_small_MPa"]), float(v["transition_strain_pct"]) / 100.0,
                             float(v["e_large_MPa"]), float(v["area_mm2"]), float(v["length_mm"]))
        fail_d = float(v["failure_load_N"]) / mp["stiffness"] + mp["toe"] / 2.0
        comp_rows.append([lig, v["e_small_MPa"], v["transition_strain_pct"], v["e_large_MPa"],
                          v["area_mm2"], v["length_mm"], v["failure_load_N"], fmt(mp["d_t"], 4),
                          fmt(mp["stiffness"], 4), fmt(mp["toe"], 4), fmt(fail_d, 4),
                          "true" if mp["toe"] <= mp["d_t"] else "false", bmc_src])
        if lig == "SSL":
            law_rows.append([lig, fmt(mp["stiffness"], 3), fmt(mp["toe"], 4), fmt(fail_d, 4),
                             fmt(float(v["failure_load_N"]), 3), "", "",
                             bmc_src + "; bilinear FE values mapped onto the law (not fitted); "
                             "failure_elongation = law elongation at the stated failure load"])

    write_csv(d / "corridors.csv",
              ["ligament", "displacement_mm", "force_mean_N", "force_sd_N", "n_specimens"],
              corridor_rows)
    write_csv(d / "ligament_laws.csv",
              ["ligament", "stiffness_N_per_mm", "toe_elongation_mm", "failure_elongation_mm",
               "failure_force_N", "n_specimens", "fit_rmse_N", "source"], law_rows)
    write_csv(d / "failure_points.csv",
              ["ligament", "specimen", "side", "level", "source_file", "nofailure_max_displacement_mm",
               "nofailure_end_displacement_mm", "nofailure_end_force_N", "failure_elongation_mm",
               "failure_force_N"], fail_rows)
    write_csv(d / "specimens.csv",
              ["ligament", "specimen", "side", "level", "point", "elongation_mm", "force_N"],
              specimen_rows)
    write_csv(d / "literature_compilation.csv",
              ["ligament", "e_small_MPa", "transition_strain_pct", "e_large_MPa", "area_mm2",
               "length_mm", "failure_load_N", "derived_transition_elongation_mm",
               "derived_stiffness_N_per_mm", "derived_toe_elongation_mm",
               "derived_failure_elongation_mm", "derived_toe_within_transition", "source"], comp_rows)

    n_total = sum(specimen_counts.values())
    n_same = sum(truncation.values())
    prov = {
        "dataset": "mattucci2015_ligaments",
        "description": "Quasi-static tensile force-displacement response of human cervical spine "
                       "ligaments (ALL, PLL, LF, ISL, CL; C2-C3..C7-T1): the per-specimen curves, "
                       "per-type mean +- SD corridors, the fit of the project's ligament law to each "
                       "mean corridor, and failure points; SSL and a literature compilation from a "
                       "secondary source.",
        "citation": MATTUCCI_CITATION,
        "citation_note": CITATION_NOTE,
        "citation_data": "Data as distributed with ARCGen (IMMC-UWaterloo/ARCGen, commit "
                         "3c1aa1724ddaf74ca95eec1fd00f22d8ee3eb386, TestCases/Mattucci Ligament Data); "
                         "Hartlen DC, Cronin DS (2022) Front Bioeng Biotechnol (ARCGen method).",
        "citation_secondary": BMC_CITATION + " Used for SSL (not tested by Mattucci) and for "
                              "literature_compilation.csv only.",
        "figure_table": "per-specimen raw curves of Mattucci & Cronin 2015 (the data behind the "
                        "paper's average curves); BMC 2010 11:151 Table 3 for the compilation.",
        "obtained": "measured: per-specimen quasi-static tensile tests (the source folder name says "
                    "'Quasi'; loading rate not recorded in shared/). Specimen curves only rounded, "
                    "corridors resampled and law parameters fitted here. SSL / "
                    "literature_compilation: stated in a secondary "
                    "compilation (finite-element input values), read from shared/notes/literature.md.",
        "units": {"displacement_mm": "mm (ligament elongation from the test's zero)",
                  "elongation_mm": "mm (specimens.csv; the same quantity as displacement_mm)",
                  "force_*_N": "N", "stiffness_N_per_mm": "N/mm (law is SI: x1000 for N/m)",
                  "toe_elongation_mm": "mm (x0.001 for m)", "failure_elongation_mm": "mm",
                  "failure_force_N": "N", "fit_rmse_N": "N", "e_*_MPa": "MPa",
                  "transition_strain_pct": "%", "area_mm2": "mm^2", "length_mm": "mm",
                  "failure_load_N": "N"},
        "sign_convention": "tension positive, elongation positive (ligaments carry no compression); "
                           "small negative forces at the start of some source curves (see "
                           "fit_diagnostics.lowest_force_N) are kept as measured.",
        "licence": "GPL-3.0 (ARCGen repository, LICENSE in shared/reference_sources/"
                   "arcgen_nbdl15g_matlab/); derived tables here carry the same licence. The BMC "
                   "compilation values are facts from a published (open-access) article.",
        "source_files": [source_entry(shared, p) for p in used_files]
                        + [source_entry(shared, ARCGEN_README), source_entry(shared, LITERATURE)],
        "excluded_source_files": {
            "reason": "files tagged '(x)' are the curves the ARCGen script excludes 'to match the "
                      "published Mattucci averaging'; they are excluded here too (from corridors, "
                      "fits and failure points).",
            "files": excluded,
        },
        **derivation("derive_mattucci2015_ligaments"),
        "specimens_used": specimen_counts,
        "fit_diagnostics": diagnostics,
        "files": {
            "corridors.csv": (
                "ligament,displacement_mm,force_mean_N,force_sd_N,n_specimens. Per type, the included "
                "*_No_Failure curves (truncated at damage onset) on a common grid of "
                f"{CORRIDOR_POINTS} equally spaced displacements from 0 to the "
                f"{CORRIDOR_END_PERCENTILE:g}th percentile (numpy linear method) of the specimens' "
                "maximum no-failure displacement. Force per specimen by linear interpolation of "
                "force over displacement (curve sorted by displacement, forces at repeated "
                "displacements averaged: the recorded displacement steps back in places, see "
                "fit_diagnostics); a specimen contributes only up to its own maximum displacement (no "
                "extrapolation), so n_specimens falls near the grid end and the mean can step down "
                "where a stiff specimen drops out (fit_diagnostics.mean_force_drops_where_a_specimen_"
                "drops_out_N); between such points it rises monotonically. force_mean_N = mean, "
                "force_sd_N = sample SD (ddof = 1) over the contributing specimens."),
            "ligament_laws.csv": (
                "ligament,stiffness_N_per_mm,toe_elongation_mm,failure_elongation_mm,failure_force_N,"
                "n_specimens,fit_rmse_N,source. spine_model.laws.tissue.ligament_elastic_force (quadratic toe "
                "F = k d^2/(2 d_toe) up to d_toe, then F = k (d - d_toe/2)) fitted by least squares "
                "to the mean corridor (all 40 grid points, unweighted; stiffness eliminated in closed "
                "form, toe by grid search + bounded Brent); fit_rmse_N = RMS of law minus corridor "
                "mean over the grid. Choice of the mean corridor over the pooled specimen points: "
                "(1) each specimen weighs the same (the number of points per specimen varies "
                "several-fold, fit_diagnostics.points_per_specimen_min_max; a pooled fit would let "
                "densely sampled specimens dominate); (2) the model needs the "
                "average ligament, and the corridor ends at the 10th percentile of the specimens' "
                "maximum displacement, so all but the shortest few specimens contribute at every "
                "grid point (n_specimens) and the mean is not biased by specimens dropping out at "
                "damage onset; "
                "(3) a pooled fit is dominated by inter-specimen scatter and drives the toe of some "
                "types to nearly zero (fit_diagnostics.pooled_points_fit_not_used, computed for "
                "comparison only). Caveat: the law is fitted only up to the corridor end "
                "(fit_diagnostics.corridor_end_mm) and is an extrapolation between there and the "
                "failure elongation (fit_diagnostics.law_at_failure compares the law's force at the "
                "median failure elongation with the median failure force). "
                "failure_elongation_mm / failure_force_N: median over the included specimens of "
                "the displacement and force at the maximum force of each Full curve. The SSL row is "
                "mapped from the BMC compilation (see literature_compilation.csv), not fitted: "
                "stiffness = E_large A / L, toe = 2 eps_t L (1 - E_small/E_large) (the law's linear "
                "branch equals the bilinear large-strain branch; since toe <= eps_t L for SSL this "
                "is the same as the law's force at eps_t L being E_small A eps_t), "
                "failure_elongation = failure_load / stiffness + toe / 2."),
            "failure_points.csv": (
                "ligament,specimen,side,level,source_file,nofailure_max_displacement_mm,"
                "nofailure_end_displacement_mm,nofailure_end_force_N,failure_elongation_mm,"
                "failure_force_N: per included specimen. nofailure_max_displacement_mm = largest "
                "displacement of the No_Failure curve (its coverage, used for the corridor grid); "
                "nofailure_end_displacement_mm / _force_N = its last point (damage onset; can lie "
                "slightly below the maximum because the displacement steps back near the end); "
                "failure_* = the maximum-force point of the Full curve. "
                "specimen id, side (capsular A/B) and level parsed from the file name (level "
                "'C7-T1csv' read as C7-T1; PLL 'C3-C5' and specimen ids C080886 / S090253 kept as "
                "in the source names)."),
            "specimens.csv": (
                "ligament,specimen,side,level,point,elongation_mm,force_N: the per-specimen "
                "force-elongation curves behind corridors.csv, long format, one row per recorded "
                "point: the *_No_Failure curve (truncated at damage onset) of every included specimen "
                "(the same specimens, order and file-name parsing as failure_points.csv, whose "
                "source_file names the curve; '(x)' files excluded), points in recorded order "
                "(point = 1-based index in the source file), not sorted, not resampled, not "
                f"smoothed; elongation rounded to {SPECIMEN_DISPLACEMENT_DECIMALS} and force to "
                f"{SPECIMEN_FORCE_DECIMALS} decimals (as corridors.csv). As measured: every curve "
                "starts at (0, 0), but the recorded elongation steps back or repeats in places "
                "(fit_diagnostics.largest_backward_displacement_step_mm) and a few forces near the "
                "start are slightly negative (fit_diagnostics.lowest_force_N). The post-damage part "
                "of the *_Full_Curves files is not included (its maximum-force point is in "
                "failure_points.csv)."),
            "literature_compilation.csv": (
                "ligament,e_small_MPa,transition_strain_pct,e_large_MPa,area_mm2,length_mm,"
                "failure_load_N (stated values, text as listed), then derived_* columns by the same "
                "mapping as the SSL row: derived_transition_elongation_mm = eps_t L, "
                "derived_stiffness_N_per_mm, derived_toe_elongation_mm, "
                "derived_failure_elongation_mm; derived_toe_within_transition = toe <= eps_t L "
                "(false means the law's force equals the bilinear one only beyond the toe, for "
                "E_small < E_large / 2)."),
        },
        "notes": [
            f"Truncation of the No_Failure curves: for {n_same} of the {n_total} included specimens "
            "the No_Failure curve ends exactly at the maximum-force point of the Full curve, so "
            "'damage onset' coincides with peak force there. Per type: "
            + ", ".join(f"{k} {truncation[k]}/{specimen_counts[k]}" for k in specimen_counts) + ".",
            "Median failure elongation vs median damage-onset displacement (end of No_Failure) vs "
            "median maximum No_Failure displacement, mm: "
            + "; ".join(f"{k} {medians[k][0]} / {medians[k][1]} / {medians[k][2]}" for k in medians)
            + ". The failure elongation is therefore not clearly beyond damage onset in this data "
            "set; the maximum displacement can exceed the end because the displacement steps back "
            "near the end.",
            *notes_join,
            "CL = capsular ligament of one facet joint (A / B = the two sides): the model's JC "
            "per side.",
            "Mattucci tested C2-C3..C7-T1 segments; the corridors pool the levels of each type.",
        ],
    }
    write_yaml(d / "provenance.yaml", prov)


# =============================================================================================
# Seed paper: Table 1 and stated findings
# =============================================================================================
def read_seed_table1(shared: Path) -> list[tuple[str, str, str, str]]:
    """(muscles, quantity, level, value text) from the seed text's Table 1."""
    lines = (shared / SEED).read_text(encoding="utf-8").splitlines()
    start = next(i for i, ln in enumerate(lines) if ln.startswith("Table 1."))
    head = next(i for i in range(start, len(lines)) if lines[i].startswith("Force (N)"))
    levels = lines[head].split("\t")[1:]
    if levels != ["C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7"]:
        raise ValueError(f"{SEED}: Table 1 levels {levels}")
    muscles = {"No muscles": "none", "Passive": "passive", "Active": "active"}
    quantity, out = None, []
    for ln in lines[head + 1:]:
        cells = [c.strip() for c in ln.split("\t")]
        if cells[0] == "Maximum tension":
            quantity = "max_tension"
        elif cells[0] == "Maximum compression":
            quantity = "max_compression"
        elif cells[0] in muscles:
            vals = [c for c in cells[1:] if c]
            if quantity is None or len(vals) != len(levels) or not all(v.isdigit() for v in vals):
                raise ValueError(f"{SEED}: bad Table 1 row {cells}")
            out += [(muscles[cells[0]], quantity, lv, v) for lv, v in zip(levels, vals)]
        elif out and ln.strip():
            break
    if len(out) != 30:
        raise ValueError(f"{SEED}: Table 1 has {len(out)} values, expected 30")
    return out


def derive_paper_table1(shared: Path, out: Path) -> None:
    d = out / "paper_table1"
    rows = read_seed_table1(shared)
    write_csv(d / "table1_disc_forces.csv", ["muscles", "quantity", "level", "force_N"],
              [list(r) for r in rows])
    prov = {
        "dataset": "paper_table1",
        "description": "Maximum intervertebral disc forces (tension, compression) per cervical level "
                       "at 8.5 g, with muscles none / passive / active: the seed paper's MODEL "
                       "prediction (MSC.visualNastran 4D + Virtual Muscle), not an experiment.",
        "citation": SEED_CITATION,
        "figure_table": "Table 1 ('Comparison of maximum disc forces in tension and compression for "
                        "8.5g acceleration case.')",
        "obtained": "model output (the paper's own multibody model), stated in the paper's Table 1; "
                    "transcribed by parsing the seed text; not experimental data.",
        "units": {"force_N": "N"},
        "sign_convention": "magnitudes as printed: max_tension = largest disc tensile force, "
                           "max_compression = largest disc compressive force, both positive numbers. "
                           "Load case: bench-top sled, T1 along x only, triangular T1 acceleration "
                           "105 ms, 8.5 g peak (1 g = 9.8 m/s^2 in the paper), no gravity.",
        "licence": "quoted from the seed paper for comparison (no licence stated in shared/seed).",
        "source_files": [source_entry(shared, SEED)],
        **derivation("derive_paper_table1"),
        "files": {"table1_disc_forces.csv": "muscles (none|passive|active),quantity "
                                            "(max_tension|max_compression),level (C2-C3..C6-C7),"
                                            "force_N (integer text as printed)"},
        "notes": ["Report these as the paper's model beside ours, never as a validation target "
                  "from experiment."],
    }
    write_yaml(d / "provenance.yaml", prov)


# Each finding: (id, case, quantity, statement, stated value, unit, verbatim quote).
# Cases: whiplash_8.5g = bench-top sled 8.5 g, muscles none; whiplash_all_g = 2.5/4.5/6.5/8.5 g,
# muscles none; whiplash_8.5g_muscles = 8.5 g, muscles none vs passive vs active.
FINDINGS = [
    ("F01", "whiplash_8.5g", "head_z_displacement_min",
     "Head vertical displacement (project reading: head CG relative to T1) reaches a peak of about "
     "60 mm below its initial height (stated as 6 cm).", "60", "mm",
     "The vertical displacement of the head reaches a peak of around 6 cm below the initial height "
     "and shows good agreement with the experimental results."),
    ("F02", "whiplash_8.5g", "head_translation_direction_during_pulse",
     "During the acceleration phase the head translates posteriorly (x < 0) and inferiorly (z < 0) "
     "relative to T1 while the spine extends.", "", "",
     "During the acceleration part of the impulse, the head translates posteriorly and inferiorly "
     "with respect to T1 as the spine extends."),
    ("F03", "whiplash_8.5g", "s_shape_time",
     "The S-shaped curvature of the cervical spine develops around 60 ms.", "60", "ms",
     "Around 60 ms time period, the development of the characteristic S-shaped curvature of the "
     "cervical spine is observed."),
    ("F04", "whiplash_8.5g", "intervertebral_rotation_sign_at_s_shape",
     "Around 60 ms the upper levels (C0-C3) are in flexion (> 0) and the lower levels (C5-T1) in "
     "extension (< 0).", "60", "ms",
     "The vertebral rotation graphs in Figure 10 depicts that during this time period the upper "
     "levels of the spine (C0-C3) are flexed while the lower levels (C5-T1) are extended as observed "
     "from the experimental results."),
    ("F05", "whiplash_8.5g", "upper_levels_flexion_to_extension_window",
     "Between 75 and 100 ms the upper levels change from flexion to extension and the neck goes into "
     "a C-shape (extension at all levels).", "75..100", "ms",
     "In the 75-100 ms time period, the upper vertebrae of the model change from flexion to "
     "extension as the whole model becomes more and more extended into a C-shaped curvature as also "
     "observed in the experiments."),
    ("F06", "whiplash_8.5g", "time_of_max_head_neck_extension",
     "Maximum extension of head and neck is reached at about 130 ms.", "130", "ms",
     "Maximum extension of the head and neck is reached at approximately 130 ms, slightly later "
     "than the experimental results."),
    ("F07", "whiplash_8.5g", "head_rebound",
     "Late in the event the head returns almost completely to its initial configuration.", "", "",
     "In the later stages of trauma the head rebounds almost completely to its initial starting "
     "configuration."),
    ("F08", "whiplash_8.5g", "s_shape_then_c_shape",
     "Sequence: S-shape (upper levels flexed, lower levels hyperextended) followed by a C-shape "
     "with extension at all cervical levels.", "", "",
     "In the resulting head-neck motion a characteristic S-shaped curvature of the neck with lower "
     "level hyperextension and upper level flexion and subsequent C-shaped curvature with extension "
     "at all levels of the entire cervical spine are observed."),
    ("F09", "whiplash_8.5g", "initial_head_retraction_without_rotation",
     "Initially the head translates backward relative to T1 without rotating, which flexes the "
     "upper joints.", "", "",
     "The differential movement between the head and T1 causes initial flexion in the upper joints "
     "as the head translates backward, without rotation, relative to T1."),
    ("F10", "whiplash_all_g", "c2c3_initial_flexion",
     "C2-C3 (the upper levels) is first forced into flexion before it extends.", "", "",
     "For the C2-C3 level of the cervical spine, the graph (Fig. 14) show that although the upper "
     "levels are initially forced into flexion in the model, the levels of flexion experienced are "
     "slightly smaller than the experimental values, which may be an indication of the model being "
     "slightly stiff in flexion in these areas."),
    ("F11", "whiplash_all_g", "monotonic_in_pulse_peak",
     "The larger the T1 pulse peak (2.5, 4.5, 6.5, 8.5 g), the larger the head rotations and "
     "translations.", "", "",
     "Model predictions for head translations and rotations are provided in Figures 11-13, From "
     "which it can be observed that the more severe the impact, the greater the rotations and "
     "translations are."),
    ("F12", "whiplash_8.5g_muscles", "disc_max_tension_trend_over_levels",
     "Within each muscle state the maximum disc tension decreases from C2-C3 to C6-C7 (Table 1: "
     "non-increasing, 0 N at C6-C7 in all three states).", "", "",
     "Within each case, the forces decrease from C2-C3 to C6-C7."),
    ("F13", "whiplash_8.5g_muscles", "disc_max_tension_passive_vs_none",
     "Passive muscles increase the maximum disc tension at each level compared with no muscles "
     "(Table 1: equal, 0 N, at C6-C7).", "", "",
     "In maximum tension predictions for 8.5g case, the inclusion of passive musculature "
     "significantly increases the values at each level."),
    ("F14", "whiplash_8.5g_muscles", "disc_max_tension_active_vs_none",
     "Active muscles bring the maximum disc tension back toward the no-muscle values.", "", "",
     "Inclusion of active musculature normalises the values towards no-muscle case, which appears "
     "to be more realistic in the light of the experimental data."),
    ("F15", "whiplash_8.5g_muscles", "disc_max_compression_active_highest",
     "Maximum disc compression is highest with active muscles.", "", "",
     "In maximum compression predictions, active muscles seem to have a considerable effect on the "
     "maximum values with relatively higher magnitudes, whereas both no muscle and passive muscle "
     "cases exhibit similar values."),
    ("F16", "whiplash_8.5g_muscles", "disc_max_compression_none_vs_passive",
     "Maximum disc compression is similar without muscles and with passive muscles.", "", "",
     "In maximum compression predictions, active muscles seem to have a considerable effect on the "
     "maximum values with relatively higher magnitudes, whereas both no muscle and passive muscle "
     "cases exhibit similar values."),
    ("F17", "whiplash_8.5g_muscles", "muscle_effect_on_kinematics",
     "Including muscles (passive or active) does not significantly change head and cervical "
     "rotations.", "", "",
     "The inclusion of the muscles into the model does not significantly alter the head and "
     "cervical spine rotations."),
    ("F18", "whiplash_8.5g_muscles", "muscle_effect_on_disc_forces",
     "Muscle tensioning changes the intervertebral forces considerably.", "", "",
     "However, the forces occurring at intervertebral levels are considerably affected due to "
     "muscle tensioning."),
]


def derive_paper_findings(shared: Path, out: Path) -> None:
    d = out / "paper_findings"
    seed = _norm_ws((shared / SEED).read_text(encoding="utf-8"))
    for f in FINDINGS:
        if _norm_ws(f[6]) not in seed:
            raise ValueError(f"{f[0]}: quote not found verbatim in shared/{SEED}: {f[6]!r}")
        if f[4] and not all(re.fullmatch(r"\d+(\.\d+)?", p) for p in f[4].split("..")):
            raise ValueError(f"{f[0]}: stated_value must be a number or 'lo..hi': {f[4]!r}")
    write_csv(d / "findings.csv",
              ["finding_id", "case", "quantity", "statement", "stated_value", "unit", "quote"],
              [list(f) for f in FINDINGS])
    prov = {
        "dataset": "paper_findings",
        "description": "The seed paper's stated, testable findings on its whiplash simulations, one "
                       "row each, with the sentence quoted verbatim.",
        "citation": SEED_CITATION,
        "figure_table": "text of 'Analysis & Results' (Figs 8-18, Table 1) and 'Conclusions'",
        "obtained": "stated in text (the paper's MODEL results, compared there with the Panjabi "
                    "bench-top experiments); quotes matched against the seed text by the derivation "
                    "script (whitespace normalised: page breaks in the text file fall inside some "
                    "sentences).",
        "units": {"stated_value": "as given in column unit; '60 mm' is the paper's '6 cm'",
                  "unit": "mm, ms or empty"},
        "sign_convention": "project conventions (SPEC section 4): head translation = head CG relative "
                           "to T1 in the initial T1 frame, x anterior, z superior, posterior and "
                           "inferior negative; intervertebral rotation upper relative to lower, "
                           "flexion positive.",
        "licence": "short verbatim quotations of the seed paper for comparison (no licence stated in "
                   "shared/seed).",
        "source_files": [source_entry(shared, SEED)],
        **derivation("derive_paper_findings"),
        "files": {"findings.csv": (
            "finding_id,case,quantity,statement,stated_value,unit,quote. case: whiplash_8.5g = "
            "bench-top sled (T1 along x only, triangular 105 ms pulse, no gravity), 8.5 g, muscles "
            "none; whiplash_all_g = the same at 2.5, 4.5, 6.5, 8.5 g, muscles none; "
            "whiplash_8.5g_muscles = 8.5 g, muscles none / passive / active. statement = our "
            "paraphrase as a checkable claim; stated_value = number from the quote, a range 'lo..hi', "
            "or empty for qualitative findings. No tolerance bands here: those are project choices "
            "kept in the config.")},
        "notes": [
            "Left out: statements that compare the paper's model with the experimental curves "
            "(higher head-rotation peak than the specimens, slower return, C2-C3 flexion smaller "
            "than experiment, C6-C7 too stiff), because the per-level experimental curves are not "
            "public (notes/literature.md) and cannot be tested here.",
            "F12/F13 as stated do not hold strictly at C6-C7, where Table 1 gives 0 N in all three "
            "muscle states; tests use non-strict comparisons there.",
        ],
    }
    write_yaml(d / "provenance.yaml", prov)


# =============================================================================================
# NBDL 15 g frontal volunteers (Ewing & Thomas 1972), head and T1 kinematics
# =============================================================================================
@dataclasses.dataclass(frozen=True)
class NBDLFrontalSource:
    """What differs between the ARCGen NBDL frontal test cases (15 g, 8 g); the derivation
    (:func:`_derive_nbdl_frontal`) is the same for both."""

    dataset: str               # output folder and provenance 'dataset'
    function: str              # the public derive_<dataset> function
    source_dir: str            # relative to shared/, the ARCGen folder (csv/ and README.md inside)
    prefix: str                # csv file prefix, e.g. 'NBDL15g'
    subjects: tuple            # source column names = output ids, in file order
    average_header: tuple      # the three statistics columns of the _PointWiseAvg files
    nominal_g: int             # nominal sled deceleration of the test series [g]
    noun: str                  # what one curve is: 'subjects' (15 g) or 'runs' (8 g)
    description: str
    figure_table: str
    testcase: str              # the ARCGen test case name
    obtained: str
    source_digits: str         # how many digits the source csv carry (text)
    mean_tolerance: float      # relative to max(1, channel peak): source mean vs recomputed mean
    zero_finding: object       # callable(context dict) -> the zero_check 'finding' text
    t1_rotation_in_radians: bool = False  # ASSUMPTION decided from the data (see the 8 g function)

    @property
    def readme(self) -> str:
        return f"{self.source_dir}/README.md"


def derive_nbdl15g_frontal(shared: Path, out: Path) -> None:
    """NBDL 15 g frontal sled volunteers (paper Fig 4): per-subject head and T1 curves + mean +-1 SD."""
    _derive_nbdl_frontal(shared, out, NBDL15G_SOURCE)


def _nbdl15g_zero_finding(c: dict) -> str:
    return (("No suspect zeros. " if c["n_suspect"] == 0 else f"{c['n_suspect']} SUSPECT zero runs, see "
             "zero_flags.csv. ")
            + "No trailing zeros: every curve is non-zero at 299 ms. The t = 0 sample is 0 in all "
            "77 curves (the offset reference; the next sample is within 2 % of the peak). "
            "Leading zero runs (at rest before motion onset; last zero sample, longest over the "
            "subjects: " + c["longest_lead_text"] + ") end with a step of 1-10 digitising steps "
            "(0.0155 mm) or smoothly (T1 y_rot: < 0.05 deg); whether a forced 0 or a replaced "
            "NaN, the error is below 0.2 mm / 0.05 deg. Most embedded zeros are where a "
            "quantised displacement touches or crosses 0; not clearly genuine: "
            + ("; ".join(c["not_consistent"]) or "none") + (
                " - these are exact zeros in the one curve whose own zero level is +-3e-13 "
                "(probably missing film frames filled with 0), but the neighbours are within 3 "
                "digitising steps (0.05 mm) of 0, so the error is negligible."
                if c["not_consistent"] and c["n_suspect"] == 0 else "."))


NBDL15G_SOURCE = NBDLFrontalSource(
    dataset="nbdl15g_frontal", function="derive_nbdl15g_frontal",
    source_dir="reference_sources/arcgen_nbdl15g_matlab", prefix="NBDL15g",
    subjects=("PID1635", "PID1636", "PID1637", "PID1638", "PID1639", "PID1641", "PID1644"),
    average_header=("pointwise_mean", "mean_minus_1SD", "mean_plus_1SD"), nominal_g=15, noun="subjects",
    description="NBDL 15 g frontal (-Gx) sled tests of 7 volunteers: head and T1 linear "
                "accelerations, displacements and rotations, head angular acceleration, per "
                "subject and the point-wise mean +-1 SD (the seed paper's Fig 4 comparison).",
    figure_table="seed paper Fig 4 (NBDL 15 g frontal volunteer corridors); ARCGen test case "
                 "'NBDL 15g Frontal', 11 channels.",
    testcase="NBDL 15g Frontal",
    obtained="measured (NBDL volunteer tests); ARCGen .mat files (IMMC-UWaterloo/ARCGen commit "
             "3c1aa17) converted to csv in shared/ with scipy.io.loadmat (10 significant "
             "digits); here reformatted into one wide table per body, rounded to 6 "
             "significant digits, no resampling, no filtering.",
    source_digits="10 significant digits", mean_tolerance=1e-6, zero_finding=_nbdl15g_zero_finding)


def _derive_nbdl_frontal(shared: Path, out: Path, source: NBDLFrontalSource) -> None:
    """One ARCGen NBDL frontal test case: per-subject (per-run) head and T1 curves + mean +-1 SD.

    Reads the ARCGen csv conversions (one file per channel, one column per subject / run; one
    point-wise mean / +-1 SD file per channel), checks the common time base, recomputes the mean
    and SD from the subjects, records every run of exact zeros (the ARCGen script replaced NaN by
    0), checks the frames of the accelerations against the displacements, and writes one wide
    table per body.
    """
    from scipy.signal import savgol_filter

    d = out / source.dataset
    src_dir = f"{source.source_dir}/csv"
    subjects = list(source.subjects)
    n_subj = len(subjects)
    noun = source.noun
    stats = ["mean", "mean_minus_1SD", "mean_plus_1SD"]
    # (body, source channel, output column, quantity, unit)
    channels = [
        ("head", "XAccel", "x_accel_g", "linear acceleration, x", "g"),
        ("head", "ZAccel", "z_accel_g", "linear acceleration, z", "g"),
        ("head", "YrotAccel", "y_rot_accel_rad_per_s2", "angular acceleration about y", "rad/s^2"),
        ("head", "XDisp", "x_disp_mm", "displacement, x", "mm"),
        ("head", "ZDisp", "z_disp_mm", "displacement, z", "mm"),
        ("head", "YrotDisp", "y_rot_deg", "rotation about y", "deg"),
        ("t1", "XAccel", "x_accel_g", "linear acceleration, x", "g"),
        ("t1", "ZAccel", "z_accel_g", "linear acceleration, z", "g"),
        ("t1", "XDisp", "x_disp_mm", "displacement, x", "mm"),
        ("t1", "ZDisp", "z_disp_mm", "displacement, z", "mm"),
        ("t1", "YrotDisp", "y_rot_deg", "rotation about y", "deg"),
    ]
    n_samples, dt_ms = 599, 0.5
    t_ref = np.arange(n_samples) * dt_ms

    def g6(x: float) -> str:  # 6 significant digits, never '-0'
        s = f"{float(x):.6g}"
        return "0" if float(s) == 0.0 else s

    def read(rel: str, expect: list[str]) -> np.ndarray:
        with open(shared / rel, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
        if rows[0] != ["time_ms"] + expect:
            raise ValueError(f"{rel}: header {rows[0]} != {['time_ms'] + expect}")
        a = np.array([[float(v) for v in r] for r in rows[1:]])
        if a.shape != (n_samples, len(expect) + 1) or not np.allclose(a[:, 0], t_ref, atol=1e-9):
            raise ValueError(f"{rel}: expected {n_samples} rows on t = 0..299 ms, dt = 0.5 ms")
        if not np.isfinite(a).all():
            raise ValueError(f"{rel}: non-finite values")
        return a[:, 1:]

    data, avg, sources = {}, {}, []
    for body, chan, *_ in channels:
        stem = f"{src_dir}/{source.prefix}_{'Head' if body == 'head' else 'T1'}_{chan}"
        data[body, chan] = read(stem + ".csv", subjects)
        avg[body, chan] = read(stem + "_PointWiseAvg.csv", list(source.average_header))
        sources += [stem + ".csv", stem + "_PointWiseAvg.csv"]
    rotation_unit_check = None
    if source.t1_rotation_in_radians:
        rotation_unit_check = _t1_rotation_unit_evidence(shared, data)
        data["t1", "YrotDisp"] = np.degrees(data["t1", "YrotDisp"])
        avg["t1", "YrotDisp"] = np.degrees(avg["t1", "YrotDisp"])

    # ---- point-wise statistics: recompute from the subjects -----------------------------------
    stat_check = {}
    sd_is_ddof1 = True
    for key in data:
        v, a = data[key], avg[key]
        mean, sd = v.mean(axis=1), v.std(axis=1, ddof=1)
        sd0 = v.std(axis=1)
        err1 = max(np.abs(a[:, 0] - sd - a[:, 1]).max(), np.abs(a[:, 0] + sd - a[:, 2]).max())
        err0 = max(np.abs(a[:, 0] - sd0 - a[:, 1]).max(), np.abs(a[:, 0] + sd0 - a[:, 2]).max())
        stat_check[f"{key[0]} {key[1]}"] = {
            "max_abs_diff_mean": f"{np.abs(mean - a[:, 0]).max():.1e}",
            "max_abs_diff_sd_ddof1": f"{err1:.1e}",
            "max_abs_diff_sd_ddof0": f"{err0:.1e}",
            "channel_peak_abs": f"{np.abs(v).max():.4g}"}
        tolerance = source.mean_tolerance * max(1.0, np.abs(v).max())
        if np.abs(mean - a[:, 0]).max() > tolerance:
            raise ValueError(f"{key}: source mean is not the mean of the {n_subj} {noun}")
        sd_is_ddof1 = sd_is_ddof1 and err1 <= 2 * tolerance < err0

    # ---- exact zeros (the ARCGen script replaced NaN by 0) -------------------------------------
    zero_rows, zero_summary = [], {}
    for body, chan, col, _, unit in channels:
        v = data[body, chan]
        for j, subj in enumerate(subjects):
            x = v[:, j]
            peak = float(np.abs(x).max())
            steps = np.abs(np.diff(x))
            quantum = float(steps[steps > 1e-6 * peak].min())  # digitising step (film: 0.0155 mm)
            # some curves carry their own zero level as +-3e-13 (offset arithmetic): an exact 0
            # inside such a curve did not come from the same arithmetic
            own_zero = bool(((x != 0) & (np.abs(x) < 1e-9 * peak)).any())
            z = np.concatenate([[False], x == 0.0, [False]])
            starts = np.flatnonzero(~z[:-1] & z[1:])
            ends = np.flatnonzero(z[:-1] & ~z[1:])  # exclusive
            for i0, i1 in zip(starts, ends):
                before = float(x[i0 - 1]) if i0 > 0 else None
                after = float(x[i1]) if i1 < n_samples else None
                if i0 == 0 and i1 == n_samples:
                    raise ValueError(f"{body} {chan} {subj}: all zero")
                if i0 == 0:
                    kind = "leading"
                    if abs(after) <= 3.01 * quantum:
                        assess, why = "consistent", ("at rest before motion onset; the curve leaves 0 "
                                                     "by at most 3 digitising steps")
                    elif abs(after) <= 0.02 * peak:
                        assess, why = "harmless", (
                            "t = 0 reference or at rest before onset; the next sample is within 2 % "
                            "of the peak, so a forced 0 or a replaced NaN cannot be told apart from "
                            "a true 0 and does not matter")
                    else:
                        assess, why = "suspect", "the curve jumps from 0 to more than 2 % of its peak"
                elif i1 == n_samples:
                    kind, assess, why = "trailing", "suspect", ("zeros to the end of the record: a NaN "
                                                                "replaced by 0 (artificial)")
                else:
                    kind = "embedded"
                    near = max(abs(before), abs(after)) <= 3.01 * quantum
                    straddle = before * after < 0 and abs(before + after) / 2 <= abs(after - before)
                    if own_zero:
                        assess = "harmless" if near else "suspect"
                        why = ("exact 0 in a curve whose own zero level is +-3e-13: probably a NaN "
                               "replaced by 0; " + ("the neighbours are within 3 digitising steps "
                                                    "of 0, so the error is at most that" if near
                                                    else "the neighbours are not near 0"))
                    elif near or straddle:
                        assess, why = "consistent", ("the quantised curve touches or crosses 0 here")
                    else:
                        assess, why = "suspect", "the curve jumps to 0 and back: probably a replaced NaN"
                key = f"{kind} {assess}"
                zero_summary[key] = zero_summary.get(key, 0) + 1
                zero_rows.append([body, col, subj, kind, f"{t_ref[i0]:g}", f"{t_ref[i1 - 1]:g}",
                                  str(i1 - i0), "" if before is None else g6(before),
                                  "" if after is None else g6(after), g6(quantum), assess, why])
    zero_summary = {k: zero_summary[k] for k in sorted(zero_summary)}
    not_consistent = [f"{r[0]} {r[1]} {r[2]} {r[4]}-{r[5]} ms ({r[10]})" for r in zero_rows
                      if r[10] != "consistent" and r[3] != "leading"]
    longest_lead = {}
    for r in zero_rows:
        if r[3] == "leading":
            longest_lead[f"{r[0]} {r[1]}"] = max(longest_lead.get(f"{r[0]} {r[1]}", 0.0), float(r[5]))
    longest_lead_text = ", ".join(f"{k} {v:g} ms" for k, v in longest_lead.items() if v > 0)
    n_suspect = sum(r[10] == "suspect" for r in zero_rows)

    # ---- frames: accelerations vs second derivatives of the displacements ---------------------
    def dd_g(x_mm: np.ndarray) -> np.ndarray:
        return savgol_filter(x_mm, 41, 3, deriv=2, delta=dt_ms * 1e-3, axis=0) * 1e-3 / 9.80665

    def smooth(a: np.ndarray) -> np.ndarray:
        return savgol_filter(a, 41, 3, axis=0)

    win = (t_ref >= 30) & (t_ref <= 200)
    sled = np.median(smooth(data["t1", "XAccel"]) - dd_g(data["t1", "XDisp"]), axis=1)
    plateau = (t_ref >= 115) & (t_ref <= 155)
    spread = float(np.sqrt(np.mean(((smooth(data["t1", "XAccel"]) - dd_g(data["t1", "XDisp"]))
                                    - sled[:, None])[win] ** 2)))
    frame_check, best_frame = {}, {}
    for body in ["head", "t1"]:
        r = np.radians(data[body, "YrotDisp"])
        ax, az = smooth(data[body, "XAccel"]), smooth(data[body, "ZAccel"])
        ddx, ddz = dd_g(data[body, "XDisp"]), dd_g(data[body, "ZDisp"])
        res = {}
        for name, (gx, gz) in {
                "as_given (sled axes)": (ax, az),
                "rotated by +y_rot (head/T1 anatomical axes)": (ax * np.cos(r) + az * np.sin(r),
                                                               -ax * np.sin(r) + az * np.cos(r)),
                "rotated by -y_rot": (ax * np.cos(r) - az * np.sin(r), ax * np.sin(r) + az * np.cos(r))
        }.items():
            ex, ez = (gx - ddx - sled[:, None])[win], (gz - ddz)[win]
            res[name] = f"x {np.sqrt(np.mean(ex ** 2)):.2f} g, z {np.sqrt(np.mean(ez ** 2)):.2f} g"
            best_frame.setdefault(body, {})[name] = float(np.mean(ex ** 2) + np.mean(ez ** 2))
        frame_check[body] = res
    if any(min(v, key=v.get) != "as_given (sled axes)" for v in best_frame.values()):
        raise ValueError(f"{source.dataset}: the as-given (sled-axis) frame hypothesis is not the best for "
                         f"head and T1 ({frame_check}); the sled-axis reading of the accelerations fails")

    # ---- units of the head angular acceleration: integrate twice, compare with the rotation ---
    from scipy.integrate import cumulative_trapezoid
    alpha = data["head", "YrotAccel"]
    omega = cumulative_trapezoid(alpha, dx=dt_ms * 1e-3, axis=0, initial=0.0)
    angle_deg = np.degrees(cumulative_trapezoid(omega, dx=dt_ms * 1e-3, axis=0, initial=0.0))
    early = t_ref <= 150
    alpha_err = np.abs(angle_deg - data["head", "YrotDisp"])[early].max(axis=0)

    def rng(body: str, chan: str, which: str, lo_t: float = 0.0, hi_t: float = 299.0) -> str:
        m = (t_ref >= lo_t) & (t_ref <= hi_t)
        x = data[body, chan][m]
        e = x.max(axis=0) if which == "max" else x.min(axis=0)
        a, b = sorted([e.min(), e.max()], key=abs)
        return f"{a:+.0f}..{b:+.0f}"

    def t_rng(body: str, chan: str) -> str:
        tt = t_ref[data[body, chan].argmax(axis=0)]
        return f"{tt.min():g}-{tt.max():g} ms"

    # the film digitising step: the most common smallest step of the displacement curves
    film_steps = []
    for body, chan, col, *_ in channels:
        if col in ("x_disp_mm", "z_disp_mm"):
            steps = np.abs(np.diff(data[body, chan], axis=0))
            film_steps += [float(s[s > 1e-6 * np.abs(data[body, chan]).max()].min()) for s in steps.T]
    film_quantum = float(np.median(film_steps))

    # ---- tables ---------------------------------------------------------------------------------
    files = {}
    for body in ["head", "t1"]:
        chans = [c for c in channels if c[0] == body]
        header = ["subject", "time_ms"] + [c[2] for c in chans]
        rows = []
        for k, subj in enumerate(subjects + stats):
            for i in range(n_samples):
                vals = [(data[body, c[1]][i, k] if k < n_subj else avg[body, c[1]][i, k - n_subj])
                        for c in chans]
                rows.append([subj, f"{t_ref[i]:g}"] + [g6(x) for x in vals])
        write_csv(d / f"{body}.csv", header, rows)
        files[f"{body}.csv"] = (
            f"{','.join(header)}; one row per subject and sample: {n_subj} {noun} (NBDL test ids) "
            "then mean, mean_minus_1SD, mean_plus_1SD (the source's point-wise statistics), "
            "599 samples each, t = 0..299 ms, dt = 0.5 ms; values rounded to 6 significant digits.")
    peak_rows = []
    for body, chan, col, _, unit in channels:
        for k, subj in enumerate(subjects + ["mean"]):
            x = data[body, chan][:, k] if k < n_subj else avg[body, chan][:, 0]
            peak_rows.append([body, col, unit, subj, g6(x.min()), f"{t_ref[x.argmin()]:g}",
                              g6(x.max()), f"{t_ref[x.argmax()]:g}"])
    write_csv(d / "peaks.csv", ["body", "channel", "unit", "subject", "min", "t_min_ms", "max",
                                "t_max_ms"], peak_rows)
    files["peaks.csv"] = ("body,channel,unit,subject,min,t_min_ms,max,t_max_ms: extremes of each "
                          "subject's curve and of the point-wise mean over 0..299 ms (first "
                          "occurrence), from the source values.")
    write_csv(d / "zero_flags.csv",
              ["body", "channel", "subject", "kind", "t_start_ms", "t_end_ms", "n_samples",
               "value_before", "value_after", "quantum", "assessment", "reason"], zero_rows)
    files["zero_flags.csv"] = (
        "every run of exact zeros in a subject curve: kind leading (starts at t = 0) / embedded / "
        "trailing (reaches 299 ms); value_before / value_after = the neighbouring non-zero samples; "
        "quantum = the smallest non-zero step of that curve (the digitising resolution, "
        f"{film_quantum:.3g} mm for the film displacements); assessment consistent / suspect.")

    prov = {
        "dataset": source.dataset,
        "description": source.description,
        "citation": [
            "Ewing CL, Thomas DJ (1972) Human Head and Neck Response to Impact Acceleration. NAMRL "
            "Monograph 21, Naval Aerospace Medical Research Laboratory, Pensacola.",
            "Data via the NHTSA Biomechanics Test Database, as packaged in ARCGen (test case "
            f"'{source.testcase}'): Hartlen DC, Cronin DS (2022) Arc-length re-parametrization and "
            "signal registration to determine a characteristic average and statistical response "
            "corridors of biomechanical data. Front Bioeng Biotechnol."],
        "citation_note": "As given in shared/" + source.readme + ".",
        "figure_table": source.figure_table,
        "obtained": source.obtained,
        "units": {
            "time_ms": "ms (0..299, dt 0.5 ms, one common time base for all subjects, checked)",
            "x_accel_g, z_accel_g": (
                "g (plot labels of the ARCGen scripts). Plausible: T1 x_accel minus the second "
                f"derivative of T1 x_disp gives a sled pulse of {np.median(sled[plateau]):.1f} g "
                f"(median over 115-155 ms) for the nominal {source.nominal_g} g test."),
            "y_rot_accel_rad_per_s2": (
                "rad/s^2. The ARCGen-Python label says rad/s^2, the MATLAB script deg/s^2. "
                "Decided by the data: integrating y_rot_accel twice as rad/s^2 (trapezoid, from "
                "rest at t = 0) reproduces the measured head y_rot (deg) within "
                f"{alpha_err.max():.1f} deg over 0-150 ms in every subject (per subject: "
                + ", ".join(f"{e:.1f}" for e in alpha_err) + " deg); as deg/s^2 it would give "
                f"{np.abs(angle_deg[early]).max() / np.degrees(1):.1f} deg instead of "
                f"{np.abs(data['head', 'YrotDisp'][early]).max():.0f} deg. Peaks "
                + rng("head", "YrotAccel", "max") + " / " + rng("head", "YrotAccel", "min")
                + " rad/s^2."),
            "x_disp_mm, z_disp_mm": f"mm (film analysis; quantised in steps of {film_quantum:.3g} mm)",
            "y_rot_deg": "deg" if rotation_unit_check is None else (
                "deg; head as given; T1 converted from the source's radians (ASSUMPTION decided from "
                "the data, see t1_rotation_unit)")},
        "sign_convention": {
            "axes": "right-handed: x anterior, y left, z superior (NBDL anatomical convention; "
                    "the same as spine_model's frame). Inferred from the data, not stated in the "
                    "source.",
            "rotation": "+y rotation = flexion (chin toward chest).",
            "verified_with_data": (
                f"in all {n_subj} {noun} (ranges over the {noun} of each {noun[:-1]}'s extreme) the head "
                f"moves forward (x_disp max {rng('head', 'XDisp', 'max')} mm) and down (z_disp min "
                f"{rng('head', 'ZDisp', 'min')} mm), flexes (y_rot max {rng('head', 'YrotDisp', 'max')}"
                f" deg at {t_rng('head', 'YrotDisp')}); the T1 moves forward (x_disp max "
                f"{rng('t1', 'XDisp', 'max')} mm) and flexes (y_rot max {rng('t1', 'YrotDisp', 'max')}"
                " deg); x accelerations are negative during the pulse (min over 50-200 ms: head "
                f"{rng('head', 'XAccel', 'min', 50, 200)} g, T1 {rng('t1', 'XAccel', 'min', 50, 200)} g)."
                + (f" The T1 rises (z_disp max {rng('t1', 'ZDisp', 'max')} mm at {t_rng('t1', 'ZDisp')})."
                   if data["t1", "ZDisp"].max(axis=0).min() > 10.0 else
                   f" The T1 z displacement has no common direction (z_disp max {rng('t1', 'ZDisp', 'max')}"
                   f" mm, min {rng('t1', 'ZDisp', 'min')} mm).")),
            "frames": (
                "Not documented in the source. Displacements and rotations: relative to the sled "
                "(a ground-fixed displacement would be metres at sled speed; confirmed by (1)). "
                "Accelerations: the data say they are ABSOLUTE (inertial) accelerations with "
                "components along the SLED axes, not along the head / T1 anatomical axes: "
                "(1) T1 x_accel minus the second derivative of T1 x_disp is the same curve in all "
                f"{n_subj} {noun} (within {spread:.1f} g of the median over 30-200 ms, rms), below "
                f"{np.abs(sled[t_ref < 30]).max():.1f} g before 30 ms, a plateau of "
                f"{np.median(sled[plateau]):.1f} g (median over 115-155 ms) and below "
                f"{np.abs(sled[t_ref > 215]).max():.1f} g after 215 ms, i.e. the sled deceleration; "
                "(2) rotating the accelerations by the head / T1 angle (head up to "
                f"{data['head', 'YrotDisp'].max():.0f} deg) makes them disagree more with the second "
                "derivatives of the displacements (see frame_check). Use x/z accelerations as "
                "sled-axis components; "
                "y_rot_accel is frame independent for planar motion."),
        },
        "licence": f"GPL-3.0 (ARCGen repository; its LICENSE in shared/{source.source_dir}/); the "
                   "underlying NBDL data are public US-government data (NHTSA Biomechanics Test "
                   "Database).",
        "source_files": [source_entry(shared, p) for p in sources + [source.readme]],
        **derivation(source.function),
        "files": files,
        "subjects": subjects,
        "pointwise_statistics": {
            "source": "the mean / mean-1SD / mean+1SD files are the source's point-wise statistics "
                      f"over the {n_subj} {noun} at each sample (not ARCGen arc-length corridors)",
            "recomputed": f"mean and sample SD (ddof = 1) recomputed from the {n_subj} "
                          f"{noun[:-1]} curves; max |difference| per channel below (source values at "
                          f"{source.source_digits}). "
                          + ("The SD is the sample SD (ddof 1); ddof 0 does not match." if sd_is_ddof1
                             else "NOT CONFIRMED that the SD is the sample SD (ddof 1)."),
            "per_channel": stat_check},
        "zero_check": {
            "why": "the ARCGen preprocessing script replaced NaN by 0, so exact zeros may be "
                   "artificial",
            "runs": zero_summary,
            "finding": source.zero_finding({
                "n_suspect": n_suspect, "longest_lead_text": longest_lead_text,
                "not_consistent": not_consistent, "zero_rows": zero_rows, "n_curves": n_subj * len(channels),
                "film_quantum": film_quantum}),
            "rows_in_zero_flags_csv": len(zero_rows),
        },
        "frame_check": {
            "method": "Savitzky-Golay (41 samples = 20 ms, cubic) second derivative of the "
                      "displacements and the same smoothing of the accelerations; sled pulse = "
                      "median over subjects of (T1 x_accel - T1 x_disp''); rms over 30-200 ms and "
                      "all subjects of a_x - x'' - sled and a_z - z'' for three frame hypotheses",
            "rms_residual": frame_check,
            "conclusion": "the as-given (sled-axis) hypothesis has the smallest residual for head "
                          "and T1",
        },
    }
    if rotation_unit_check is not None:
        prov["t1_rotation_unit"] = rotation_unit_check
    write_yaml(d / "provenance.yaml", prov)


# ---- NBDL 8 g frontal (the same volunteer pool, 10 runs) --------------------------------------
def derive_nbdl8g_frontal(shared: Path, out: Path) -> None:
    """NBDL 8 g frontal sled runs (the issue's calibration set for the neck-muscle controller):
    per-run head and T1 curves + the source's point-wise mean +-1 SD, curated like 15 g."""
    _derive_nbdl_frontal(shared, out, NBDL8G_SOURCE)


def _t1_rotation_unit_evidence(shared: Path, data: dict) -> dict:
    """Why the 8 g T1 y rotation is read as radians (ASSUMPTION; the source gives no unit for it).

    As given, its peaks are 0.15-0.29 while the head's are 58-86 deg in the same runs. Compared: the
    ratio of the T1 to the head peak rotation per run, under both readings, with the same ratio of
    the 15 g subjects (both channels in deg there, checked by the 15 g derivation)."""
    ref = {}
    for body in ("Head", "T1"):
        path = shared / NBDL15G_SOURCE.source_dir / "csv" / f"{NBDL15G_SOURCE.prefix}_{body}_YrotDisp.csv"
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))[1:]
        ref[body] = np.array([[float(v) for v in r[1:]] for r in rows])
    ratio15 = ref["T1"].max(axis=0) / ref["Head"].max(axis=0)
    head, t1 = data["head", "YrotDisp"], data["t1", "YrotDisp"]
    as_deg = t1.max(axis=0) / head.max(axis=0)
    as_rad = np.degrees(t1.max(axis=0)) / head.max(axis=0)
    lead = 0.5 * (head.argmax(axis=0) - t1.argmax(axis=0))
    if not (as_rad.min() > 0.5 * ratio15.min() and as_rad.max() < 2.0 * ratio15.max()):
        raise ValueError("NBDL 8 g T1 y rotation: read as radians its ratio to the head rotation "
                         f"({as_rad.min():.2f}..{as_rad.max():.2f}) is not comparable with 15 g "
                         f"({ratio15.min():.2f}..{ratio15.max():.2f}); the radian reading is not supported")
    return {
        "decision": "ASSUMPTION: the source's T1 YrotDisp of the 8 g test case is in radians (converted to "
                    "deg here); its README and file give no unit for it and the head rotation of the same "
                    "files is in deg.",
        "evidence": (
            f"ratio of T1 to head peak rotation per run: as deg {as_deg.min():.4f}..{as_deg.max():.4f}, "
            f"as rad {as_rad.min():.2f}..{as_rad.max():.2f}; the 15 g subjects (both in deg, same "
            f"volunteer pool and restraint): {ratio15.min():.2f}..{ratio15.max():.2f}. As rad the T1 peaks "
            f"are {np.degrees(t1.max(axis=0)).min():.0f}..{np.degrees(t1.max(axis=0)).max():.0f} deg "
            f"(15 g: {ref['T1'].max(axis=0).min():.0f}..{ref['T1'].max(axis=0).max():.0f} deg), reached "
            f"{lead.min():.0f}..{lead.max():.0f} ms before the head's peak; as deg the T1 would turn by "
            f"less than {t1.max():.2f} deg in an {NBDL8G_SOURCE.nominal_g} g sled test."),
        "consequence": "the 8 g T1 rotation input of the model depends on this reading; the source's "
                       "values are recoverable as radians(y_rot_deg).",
    }


def _nbdl8g_zero_finding(c: dict) -> str:
    rows = c["zero_rows"]
    leading = [r for r in rows if r[3] == "leading"]
    t0 = sum(r[4] == "0" for r in leading)
    after = {"mm": [abs(float(r[8])) for r in leading if r[1].endswith("_mm") and r[5] != "0"],
             "deg": [abs(float(r[8])) for r in leading if r[1].endswith("_deg") and r[5] != "0"]}
    steps = [abs(float(r[8])) / float(r[9]) for r in leading if r[5] != "0" and r[1].endswith(("_mm", "_deg"))]
    n_trailing = sum(r[3] == "trailing" for r in rows)
    return (("No suspect zeros. " if c["n_suspect"] == 0 else f"{c['n_suspect']} SUSPECT zero runs, see "
             "zero_flags.csv. ")
            + ("No trailing zeros: every curve is non-zero at 299 ms. " if n_trailing == 0 else
               f"{n_trailing} trailing zero runs (see zero_flags.csv). ")
            + f"The t = 0 sample is 0 in {t0} of {c['n_curves']} curves (the offset reference). Leading "
            "zero runs (at rest before motion onset; last zero sample, longest over the runs: "
            + c["longest_lead_text"] + ") end with a first non-zero sample of at most "
            f"{max(after['mm'], default=0.0):.3g} mm (displacements) / {max(after['deg'], default=0.0):.3g} deg "
            f"(rotations), at most {max(steps, default=0.0):.0f} digitising steps of its curve; whether a "
            "forced 0 or a replaced NaN, the error is at most that. Embedded zero runs not clearly genuine: "
            + ("; ".join(c["not_consistent"]) or "none") + ".")


NBDL8G_SOURCE = NBDLFrontalSource(
    dataset="nbdl8g_frontal", function="derive_nbdl8g_frontal",
    source_dir="reference_sources/arcgen_nbdl8g_matlab", prefix="NBDL8g",
    subjects=("test_1587", "test_1588", "test_1590", "test_1592", "test_1593", "test_1594", "test_1595",
              "test_1596", "test_1597", "test_1649"),
    average_header=("mean", "mean_minus_SD", "mean_plus_SD"), nominal_g=8, noun="runs",
    description="NBDL 8 g frontal (-Gx) sled tests, 10 runs (NBDL test numbers; several runs may be the "
                "same volunteer, the 8 g and 15 g series used the same pool): head and T1 linear "
                "accelerations, displacements and rotations, head angular acceleration, per run and the "
                "point-wise mean +-1 SD.",
    figure_table="ARCGen test case 'NBDL 8g Frontal' (tag R2021d), 11 channels; the seed paper names the "
                 "8 g NBDL tests beside the 15 g ones (SPEC, Fig 4 row) but shows no 8 g corridors.",
    testcase="NBDL 8g Frontal",
    obtained="measured (NBDL volunteer tests); ARCGen .mat files (IMMC-UWaterloo/ARCGen tag R2021d, "
             "commit 87be9f0) converted to csv in shared/ (about 6 significant digits, equal to the .mat "
             "within 5e-5 per the source README); here reformatted into one wide table per body, "
             "rounded to 6 significant digits, T1 y rotation converted from radians (ASSUMPTION, see "
             "t1_rotation_unit), no resampling, no filtering.",
    source_digits="about 6 significant digits: each value rounded by <= 5e-6 relative, so the recomputed "
                  "mean may differ by up to 1e-5 x the channel peak",
    mean_tolerance=1e-5, zero_finding=_nbdl8g_zero_finding, t1_rotation_in_radians=True)


# =============================================================================================
# Thoracic and lumbar segment data of the SAFER HBM validation catalogue
# =============================================================================================
SAFER_DIR = "reference_sources/saferhbm_validation"
SAFER_COMMIT = "c8d9b769dde7121fdfb40a0823663146a59249b4"
SAFER_LICENCE = ("Apache-2.0 (saferhbm/validation repository, LICENSE in "
                 "shared/reference_sources/saferhbm_validation/); the underlying measurements are "
                 "published in {}.")
SAFER_CITATION_NOTE = ("Citation as given in shared/" + SAFER_README + " (no title is added where "
                       "the README gives none).")
PROJECT_FRAME = ("spine_model frame: x anterior, y left, z superior; rotations right-handed about "
                 "these axes, so +rot_y = flexion, +rot_x = RIGHT lateral bending, +rot_z = LEFT "
                 "axial rotation; forces / displacements of the upper vertebra relative to the lower: "
                 "+z = tension (distraction), +x = anterior shear, +y = left shear.")
LEVELS_THORACIC = [f"T{i}-T{i + 1}" for i in range(1, 12)]


def _safer_obtained(what: str) -> str:
    return (f"{what} as distributed in the SAFER HBM validation catalogue (saferhbm/validation "
            f"commit {SAFER_COMMIT}); the catalogue README says almost all of its curves were "
            "digitised by the SAFER team from the papers' figures (WebPlotDigitizer)")


def _read_semicolon_table(path: Path) -> tuple[list[str], list[list[str]]]:
    """';'-separated file with an optional UTF-8 BOM: (header cells, data rows as cell lists)."""
    lines = path.read_text(encoding="utf-8-sig").splitlines()
    head = [c.strip() for c in lines[0].split(";")]
    rows = [[c.strip() for c in ln.split(";")] for ln in lines[1:] if ln.strip()]
    return head, rows


def _column_pairs(path: Path, xname: str, yname: str) -> tuple[dict[int, list[tuple[int, float, float]]],
                                                               dict]:
    """Column pairs ``<x>k;<y>k`` of a SAFER file: {k: [(row, x, y), ...]} (row = 1-based data row).

    Blank cells end a curve; a value after a blank, or a half-filled pair, is an error. Returns also
    format notes: header pairs without data, trailing empty header cells, cells written in
    scientific notation (3 significant digits in these files).
    """
    head, rows = _read_semicolon_table(path)
    trailing = 0
    while head and head[-1] == "":
        head.pop()
        trailing += 1
    if len(head) % 2:
        raise ValueError(f"{path}: odd number of header cells {head}")
    curves: dict[int, list[tuple[int, float, float]]] = {}
    empty, sci, sci_rows = [], 0, set()
    for j in range(0, len(head), 2):
        mx, my = re.fullmatch(rf"{xname}(\d+)", head[j]), re.fullmatch(rf"{yname}(\d+)", head[j + 1])
        if not mx or not my or mx.group(1) != my.group(1):
            raise ValueError(f"{path}: unexpected header pair {head[j:j + 2]}")
        k = int(mx.group(1))
        pts, ended = [], False
        for i, cells in enumerate(rows, start=1):
            x = cells[j] if j < len(cells) else ""
            y = cells[j + 1] if j + 1 < len(cells) else ""
            if x == "" and y == "":
                ended = True
                continue
            if x == "" or y == "" or ended:
                raise ValueError(f"{path}: column pair {k}, data row {i}: gap or half-filled pair")
            n_sci = sum(bool(re.search(r"[eE][+-]?\d", c)) for c in (x, y))
            sci += n_sci
            if n_sci:
                sci_rows.add(i)
            pts.append((i, float(x), float(y)))
        if pts:
            curves[k] = pts
        else:
            empty.append(f"{head[j]};{head[j + 1]}")
    if list(curves) != sorted(curves):
        raise ValueError(f"{path}: column pairs out of order")
    return curves, {"empty_header_pairs": empty, "trailing_empty_header_cells": trailing,
                    "cells_in_scientific_notation": sci, "scientific_rows": sorted(sci_rows)}


# ---------------------------------------------------------------------------------------------
# Panjabi 1976: thoracic FSU axial tension / compression flexibility
# ---------------------------------------------------------------------------------------------
PANJABI1976_DIR = f"{SAFER_DIR}/Panjabi-1976-thoracic-spine/experiment_data"
PANJABI1976_FILES = [("tension", "tension_panjabi.csv"), ("compression", "compression_panjabi.csv")]
PANJABI1976_TEST_LOAD_N = 160.0  # the SAFER notebook's test load (catalogue README), see provenance
PANJABI1976_CITATION = "Panjabi MM, Brand RA, White AA (1976) JBJS 58-A(5):642-652."


def _digitising_quantum(values: np.ndarray, max_denominator: int = 1000) -> int | None:
    """Smallest n <= max_denominator with every value an integer multiple of 1/n (to 1e-9)."""
    for n in range(1, max_denominator + 1):
        if np.all(np.abs(values * n - np.round(values * n)) < 1e-9):
            return n
    return None


def derive_panjabi1976_thoracic_axial(shared: Path, out: Path) -> None:
    """Panjabi et al. 1976: axial tension / compression flexibility of T1-T2..T11-T12."""
    d = out / "panjabi1976_thoracic_axial"
    rows, raw = [], {}
    for load, fname in PANJABI1976_FILES:
        a = np.loadtxt(shared / PANJABI1976_DIR / fname, delimiter=",", ndmin=2)
        if a.shape != (11, 2) or not np.array_equal(a[:, 0], np.arange(1, 12)):
            raise ValueError(f"{fname}: expected FSU index 1..11 in column 1, got {a[:, 0]}")
        if not np.all(a[:, 1] > 0):
            raise ValueError(f"{fname}: non-positive flexibility")
        raw[load] = a[:, 1]
        for (idx, flex), level in zip(a, LEVELS_THORACIC):
            rows.append([level, load, str(int(idx)), fmt(flex, 4),
                         fmt(flex * PANJABI1976_TEST_LOAD_N / 1000.0, 5)])
    write_csv(d / "axial_flexibility.csv",
              ["level", "load", "fsu_index", "flexibility_mm_per_1000N", "displacement_at_160N_mm"],
              rows)
    quantum = _digitising_quantum(np.concatenate(list(raw.values())))
    t_gt_c = [lv for lv, t, c in zip(LEVELS_THORACIC, raw["tension"], raw["compression"]) if t > c]
    t_le_c = [lv for lv in LEVELS_THORACIC if lv not in t_gt_c]
    prov = {
        "dataset": "panjabi1976_thoracic_axial",
        "description": "Axial flexibility (displacement per axial force) of the thoracic functional "
                       "spinal units T1-T2..T11-T12 in tension and in compression, and the "
                       "corresponding displacement at the 160 N test load.",
        "citation": PANJABI1976_CITATION,
        "citation_note": SAFER_CITATION_NOTE,
        "figure_table": "the paper's per-FSU tension / compression flexibility values; the figure or "
                        "table number is not recorded in the SAFER catalogue README.",
        "obtained": _safer_obtained("per-FSU flexibility values") + ". All 22 source "
                    f"values are integer multiples of 1/{quantum} mm per 1000 N (to 1e-9), i.e. "
                    "quantised by the digitising resolution. Reformatted "
                    "here (tidy long table, flexibility rounded to 1e-4); displacement_at_160N_mm "
                    "computed.",
        "units": {
            "flexibility_mm_per_1000N": "mm per 1000 N (= mm/kN = 1e-3 mm/N), as in the source "
                                        "(catalogue README)",
            "displacement_at_160N_mm": "mm: flexibility x 160 N / 1000 N (the SAFER notebook "
                                       "multiplies the source values by 0.16 to get the displacement "
                                       "at the 160 N test load, catalogue README; the 160 N is taken "
                                       "from there, not checked against the paper), from the "
                                       "unrounded source value, rounded to 1e-5 mm",
            "fsu_index": "the source's FSU index, 1 = T1-T2 ... 11 = T11-T12"},
        "sign_convention": {
            "source": "magnitudes: the source gives one positive flexibility per FSU and load "
                      "direction (file tension_panjabi.csv / compression_panjabi.csv).",
            "kept": "positive magnitudes kept: displacement_at_160N_mm is the elongation under "
                    "tension and the shortening under compression, both positive.",
            "project_frame": PROJECT_FRAME + " Tension: F_z = +160 N, upper-vertebra z "
                             "displacement = +displacement_at_160N_mm. Compression: F_z = -160 N, "
                             "z displacement = -displacement_at_160N_mm.",
        },
        "licence": SAFER_LICENCE.format("Panjabi et al. 1976"),
        "source_files": [source_entry(shared, f"{PANJABI1976_DIR}/{f}") for _, f in PANJABI1976_FILES]
                        + [source_entry(shared, SAFER_README)],
        **derivation("derive_panjabi1976_thoracic_axial"),
        "files": {
            "axial_flexibility.csv": "level,load,fsu_index,flexibility_mm_per_1000N,"
                                     "displacement_at_160N_mm; one row per FSU and load (tension "
                                     "first, then compression), T1-T2..T11-T12 (22 rows). Source "
                                     "format: comma-separated, no header, 'index, value'.",
        },
        "notes": [
            "Observation (data): tension flexibility exceeds compression flexibility at "
            f"{len(t_gt_c)} of 11 levels; not at " + (", ".join(t_le_c) or "none") + ".",
            "Only axial tension / compression; the paper's other load directions are not in the "
            "catalogue.",
        ],
    }
    write_yaml(d / "provenance.yaml", prov)


# ---------------------------------------------------------------------------------------------
# Wilke 2017: thoracic axial rotation Mz - gamma, T1-T2..T11-T12, up to 7.5 Nm
# ---------------------------------------------------------------------------------------------
WILKE_DIR = f"{SAFER_DIR}/Wilke-2017-thoracic-spine/experiment_data"
WILKE_CITATION = ("Wilke H-J, Herkommer A, Werner K, Liebsch C (2017) PLoS ONE 12(5):e0177823.")


def _wilke_files(level: str) -> tuple[str, str]:
    return f"{WILKE_DIR}/M_axial{level}.txt", f"{WILKE_DIR}/gamma_axial{level}.txt"


def derive_wilke2017_thoracic_axial_rotation(shared: Path, out: Path) -> None:
    """Wilke et al. 2017: axial-rotation loading curve (moment Mz vs rotation gamma) per level."""
    d = out / "wilke2017_thoracic_axial_rotation"
    curve_rows, summary_rows, sources, differing = [], [], [], []
    fall_m, fall_g, min_rot_loaded, near_zero = 0.0, {}, math.inf, 0.0
    for level in LEVELS_THORACIC:
        fm, fg = _wilke_files(level)
        sources += [fm, fg]
        m = np.loadtxt(shared / fm, delimiter=",", ndmin=2)
        g = np.loadtxt(shared / fg, delimiter=",", ndmin=2)
        if m.shape[1] != 2 or g.shape[1] != 2 or len(m) != len(g) or len(m) < 50:
            raise ValueError(f"{level}: moment {m.shape} and rotation {g.shape} do not pair by row")
        tm, tg = m[:, 0], g[:, 0]
        if m[-1, 1] != m[:, 1].max() or g[-1, 1] != g[:, 1].max():
            raise ValueError(f"{level}: the last row is not the peak moment and peak rotation")
        same = bool(np.array_equal(tm, tg))
        fall_m = max(fall_m, float((np.maximum.accumulate(m[:, 1]) - m[:, 1]).max()))
        fall_g[level] = float((np.maximum.accumulate(g[:, 1]) - g[:, 1]).max())
        loaded = m[:, 1] >= 0.1
        min_rot_loaded = min(min_rot_loaded, float(g[loaded, 1].min()))
        near_zero = max(near_zero, float(-min(m[:, 1].min(), g[:, 1].min())))
        scale = float(tm @ tg / (tm @ tm))
        resid = float(np.abs(tg - scale * tm).max())
        if not same:
            if resid > 0.05:
                raise ValueError(f"{level}: rotation times are not a stretched copy of the moment "
                                 f"times (max deviation {resid:.3f} s)")
            differing.append(f"{level}: {len(m)} rows each, moment times 0..{tm[-1]:g} s, rotation "
                             f"times 0..{tg[-1]:g} s; rotation time = {scale:.4f} x moment time "
                             f"(max deviation {resid:.3f} s; median sample spacing "
                             f"{np.median(np.diff(tm)):.2f} s)")
        for i in range(len(m)):
            curve_rows.append([level, str(i + 1), fmt(tm[i], 2), fmt(tg[i], 2), fmt(m[i, 1], 2),
                               fmt(g[i, 1], 2)])
        by_time = "" if same else fmt(float(np.interp(tm[-1], tg, g[:, 1])), 2)
        summary_rows.append([level, str(len(m)), "true" if same else "false", fmt(scale, 4),
                             fmt(tm[-1], 2), fmt(tg[-1], 2), fmt(m[-1, 1], 2), fmt(g[-1, 1], 2),
                             fmt(float(m[:, 1].max()), 2), fmt(float(g[:, 1].max()), 2), by_time])
    write_csv(d / "loading_curves.csv",
              ["level", "point", "time_moment_s", "time_rotation_s", "moment_Nm", "rotation_deg"],
              curve_rows)
    write_csv(d / "summary.csv",
              ["level", "points", "time_bases_identical", "rotation_time_scale", "end_time_moment_s",
               "end_time_rotation_s", "moment_end_Nm", "rotation_end_deg", "moment_max_Nm",
               "rotation_max_deg", "rotation_at_moment_end_if_paired_by_time_deg"],
              summary_rows)
    by_time_txt = "; ".join(f"{r[0]}: {r[7]} deg by row, {r[10]} deg by time" for r in summary_rows
                            if r[2] == "false")
    prov = {
        "dataset": "wilke2017_thoracic_axial_rotation",
        "description": "Axial-rotation loading curves (pure axial moment Mz from 0 to 7.5 Nm vs "
                       "segmental axial rotation gamma) of the thoracic segments T1-T2..T11-T12; "
                       "one curve per level (apparently one processed / representative curve, per "
                       "the catalogue README).",
        "citation": WILKE_CITATION + " (CC-BY; raw data available from the journal, per the "
                                     "catalogue README.)",
        "citation_note": SAFER_CITATION_NOTE,
        "figure_table": "not recorded; the SAFER notebook reads the supplementary xlsx "
                        "(pone.0177823.s002.xlsx, not in shared/); the catalogue's text files hold "
                        "the axial-rotation time series only.",
        "obtained": _safer_obtained("time series of moment and rotation (text files, 2 decimals)")
                    + ". How these text files were made (digitised, or exported from the journal's "
                      "supplementary xlsx) is not recorded; the README calls them 'apparently one "
                      "processed/representative curve'. Paired here into moment-rotation curves BY ROW, no resampling: see "
                      "pairing. Values as in the source (2 decimals; '-0.0' written 0.00).",
        "pairing": {
            "method": "row i of M_axial<level>.txt is paired with row i of gamma_axial<level>.txt; "
                      "both time columns are kept (time_moment_s, time_rotation_s).",
            "why": "the catalogue README says both files of a level share one time base. That holds "
                   f"for {11 - len(differing)} of the 11 levels (time columns identical row by row), "
                   f"not for {len(differing)}: " + "; ".join(differing) + ". In all 11 levels the "
                   "two files have the same number of rows and the last row holds both the peak "
                   "moment and the peak rotation; in the differing levels the rotation time axis is "
                   "a uniformly stretched copy of the moment time axis, not an independent "
                   "sampling. So the rows are taken as the same samples (one of the two time axes "
                   "mis-scaled). Pairing by time instead (interpolation) would leave the end of the "
                   "longer series without a partner and gives at the end of loading: "
                   + by_time_txt + " (summary.csv, rotation_at_moment_end_if_paired_by_time_deg). "
                   "Which time axis is right cannot be decided from shared/; the moment-rotation "
                   "curve by row does not depend on it.",
        },
        "units": {"time_moment_s, time_rotation_s": "s (from the start of loading)",
                  "moment_Nm": "Nm (axial moment Mz)", "rotation_deg": "degree (axial rotation gamma)",
                  "rotation_time_scale": "1 (least-squares factor, rotation time = factor x moment "
                                         "time)"},
        "sign_convention": {
            "source": "Mz and gamma both rise from 0 to positive values (up to 7.5 Nm); the side "
                      "(left / right axial rotation) is not stated in the catalogue.",
            "kept": "source signs kept. Moment and rotation share the sign: wherever the moment is "
                    f"at least 0.1 Nm the rotation is at least {min_rot_loaded:g} deg; negative "
                    f"values (down to -{near_zero:g}) occur only near zero at the start.",
            "project_frame": PROJECT_FRAME + " These are axial rotations about z; because the side "
                             "is not stated, compare magnitudes (if it is left axial rotation, "
                             "rot_z = +rotation_deg, M_z = +moment_Nm).",
        },
        "licence": SAFER_LICENCE.format("Wilke et al. 2017 (PLoS ONE, CC-BY)"),
        "source_files": [source_entry(shared, p) for p in sources] + [source_entry(shared, SAFER_README)],
        **derivation("derive_wilke2017_thoracic_axial_rotation"),
        "files": {
            "loading_curves.csv": "level,point,time_moment_s,time_rotation_s,moment_Nm,rotation_deg; "
                                  "one row per source row (point = 1-based row), levels T1-T2..T11-T12, "
                                  "loading from 0 to about 7.5 Nm only (no unloading). Source format: "
                                  "comma-separated, no header, 'time, value'. As in the source, the "
                                  "first two times are both 0 (0.0 and -0.0) in some levels, and the "
                                  "curves are not strictly monotone: the moment falls below its "
                                  f"running maximum by at most {fall_m:.2f} Nm, the rotation by at "
                                  f"most {max(fall_g.values()):.2f} deg (in "
                                  f"{max(fall_g, key=fall_g.get)}; elsewhere at most "
                                  f"{sorted(fall_g.values())[-2]:.2f} deg).",
            "summary.csv": "level,points,time_bases_identical,rotation_time_scale,end_time_moment_s,"
                           "end_time_rotation_s,moment_end_Nm,rotation_end_deg,moment_max_Nm,"
                           "rotation_max_deg,rotation_at_moment_end_if_paired_by_time_deg: per level, "
                           "from the source values; *_end = last row (end of loading); "
                           "rotation_at_moment_end_if_paired_by_time_deg = the rotation interpolated "
                           "at the last moment time on the rotation's own time axis (only where the "
                           "time bases differ; held at the last value beyond its end), for "
                           "comparison only.",
        },
        "notes": [
            "Only axial rotation is available as text; flexion / extension and lateral bending are "
            "in the supplementary xlsx, which is not in shared/ (catalogue README).",
            f"The end moment is {min(float(r[6]) for r in summary_rows):g}-"
            f"{max(float(r[6]) for r in summary_rows):g} Nm, not exactly 7.5 Nm: compare at the "
            "curve's own end point or interpolate on the curve.",
        ],
    }
    write_yaml(d / "provenance.yaml", prov)


# ---------------------------------------------------------------------------------------------
# Wilke 2017 abstract: thoracic range of motion at +-7.5 Nm, all three planes (notes/literature.md)
# ---------------------------------------------------------------------------------------------
WILKE_ROM_HEADING = "## Thoracic segment range of motion at"
WILKE_ROUNDING_DEG = 0.5  # half the last digit of a value stated in whole degrees ("14°")
# (direction, pattern in the literature.md paragraph); the groups are read below
WILKE_ROM_PATTERNS = {
    "flexion_extension": r"flexion / extension (T\d+-T\d+) (\d+)\u00b0, every other level (T\d+-T\d+) "
                         r"\u2026 (T\d+-T\d+) between (\d+)\u00b0 and (\d+)\u00b0 on average",
    "lateral_bending": r"lateral bending (T\d+)-(T\d+) (\d+)\u2013(\d+)\u00b0, (T\d+)-(T\d+) (\d+)\u2013(\d+)\u00b0",
    "axial_rotation": r"axial rotation (T\d+)-(T\d+) (\d+)\u2013(\d+)\u00b0, (T\d+)-(T\d+) (\d+)\u2013(\d+)\u00b0",
}


def read_wilke_rom_paragraph(shared: Path) -> tuple[str, str]:
    """(heading, paragraph joined into one line) of notes/literature.md for the Wilke 2017 range of motion."""
    lines = (shared / LITERATURE).read_text(encoding="utf-8").splitlines()
    starts = [i for i, ln in enumerate(lines) if ln.startswith(WILKE_ROM_HEADING) and "Wilke" in ln]
    if len(starts) != 1:
        raise ValueError(f"{LITERATURE}: expected one heading '{WILKE_ROM_HEADING} ... (Wilke ...)', found {len(starts)}")
    body = []
    for ln in lines[starts[0] + 1:]:
        if not ln.strip() or ln.startswith("#"):
            break
        body.append(ln)
    return lines[starts[0]], _norm_ws(" ".join(body))


def _levels_between(upper: str, lower: str) -> list[str]:
    """T1, T7 -> T1-T2 ... T6-T7 (the segments of a span of vertebrae)."""
    first, last = int(upper[1:]), int(lower[1:])
    if not 1 <= first < last <= 12:
        raise ValueError(f"{LITERATURE}: Wilke 2017 span {upper}-{lower} is not a thoracic span")
    return [f"T{i}-T{i + 1}" for i in range(first, last)]


def wilke_rom_rows(shared: Path) -> tuple[float, list[dict], str, str]:
    """(test moment [Nm], one row per level and direction with the stated full range as value or band,
    heading, paragraph)."""
    heading, text = read_wilke_rom_paragraph(shared)
    moment = re.search(r"pure moments \u00b1(\d+(?:\.\d+)?) N m", text)
    if not moment or "Full range of motion (both directions together)" not in text:
        raise ValueError(f"{LITERATURE}: the Wilke 2017 paragraph no longer states the moment and "
                         f"'Full range of motion (both directions together)': {text}")
    rows = []

    def add(levels, direction, low, high, span, phrase):
        for level in levels:
            rows.append({"level": level, "direction": direction, "stated_as": "value" if low == high else "band",
                         "stated_low": float(low), "stated_high": float(high), "span": span, "as_listed": phrase})

    for direction, pattern in WILKE_ROM_PATTERNS.items():
        m = re.search(pattern, text)
        if not m:
            raise ValueError(f"{LITERATURE}: no Wilke 2017 {direction} statement matching '{pattern}' in: {text}")
        g = m.groups()
        if direction == "flexion_extension":
            add([g[0]], direction, g[1], g[1], g[0], m.group(0))
            first, last = int(g[2].split("-")[0][1:]), int(g[3].split("-")[1][1:])
            add(_levels_between(f"T{first}", f"T{last}"), direction, g[4], g[5], f"{g[2]} \u2026 {g[3]}", m.group(0))
        else:
            add(_levels_between(g[0], g[1]), direction, g[2], g[3], f"{g[0]}-{g[1]}", m.group(0))
            add(_levels_between(g[4], g[5]), direction, g[6], g[7], f"{g[4]}-{g[5]}", m.group(0))
    for direction in WILKE_ROM_PATTERNS:
        got = [r["level"] for r in rows if r["direction"] == direction]
        if got != LEVELS_THORACIC:
            raise ValueError(f"{LITERATURE}: Wilke 2017 {direction} covers {got}, expected each of {LEVELS_THORACIC} once")
    return float(moment.group(1)), rows, heading, text


def derive_wilke2017_thoracic_rom_abstract(shared: Path, out: Path) -> None:
    """Wilke et al. 2017 abstract (as listed in notes/literature.md): full range of motion at
    +-7.5 Nm per thoracic level and direction, as a stated value or a band over levels."""
    d = out / "wilke2017_thoracic_rom_abstract"
    moment, rows, heading, text = wilke_rom_rows(shared)
    table = []
    for r in rows:
        pad = WILKE_ROUNDING_DEG if r["stated_as"] == "value" else 0.0
        low, high = r["stated_low"] - pad, r["stated_high"] + pad
        table.append([r["level"], r["direction"], fmt(moment, 1), r["stated_as"], fmt(r["stated_low"], 1),
                      fmt(r["stated_high"], 1), fmt(low, 1), fmt(high, 1), fmt(low / 2, 2), fmt(high / 2, 2),
                      r["span"], r["as_listed"]])
    write_csv(d / "ranges.csv",
              ["level", "direction", "moment_Nm", "stated_as", "stated_low_deg", "stated_high_deg",
               "band_low_deg", "band_high_deg", "one_direction_low_deg", "one_direction_high_deg", "span",
               "as_listed"], table)
    # cross-check: the axial-rotation loading curves of the same paper (one direction, to ~7.5 Nm)
    summary = {}
    for level in LEVELS_THORACIC:
        fm, fg = _wilke_files(level)
        m, g = np.loadtxt(shared / fm, delimiter=","), np.loadtxt(shared / fg, delimiter=",")
        summary[level] = (float(m[-1, 1]), float(g[-1, 1]))
    axial = {r["level"]: r for r in rows if r["direction"] == "axial_rotation"}
    inside = [lv for lv in LEVELS_THORACIC
              if axial[lv]["stated_low"] <= 2 * summary[lv][1] <= axial[lv]["stated_high"]]
    cross = [f"{lv}: curve end {summary[lv][1]:.2f} deg at {summary[lv][0]:.2f} Nm, x 2 = {2 * summary[lv][1]:.2f} deg "
             f"against the abstract's axial range {axial[lv]['stated_low']:g}-{axial[lv]['stated_high']:g} deg"
             for lv in LEVELS_THORACIC]
    cross.append(f"{len(inside)} of {len(LEVELS_THORACIC)} levels fall inside the abstract band when the one-direction "
                 "curve end is doubled (symmetric split): the catalogue's curves ('apparently one processed / "
                 "representative curve') are mostly below the abstract's average ranges. The axial fit stays on the "
                 "curves (reference_data/wilke2017_thoracic_axial_rotation); the abstract's axial bands are kept "
                 "here for comparison only.")
    prov = {
        "dataset": "wilke2017_thoracic_rom_abstract",
        "description": "Full range of motion (both directions together) of the thoracic segments T1-T2 ... "
                       "T11-T12 at pure moments of +-7.5 Nm, with the costovertebral joints, as stated in "
                       "the abstract of Wilke et al. 2017: flexion / extension and lateral bending (the "
                       "fit targets of the thoracic levels in these planes) and axial rotation (comparison "
                       "only). One row per level and direction.",
        "citation": WILKE_CITATION + " Abstract, as listed in shared/notes/literature.md.",
        "citation_note": "Journal, volume and article number as in shared/notes/literature.md; author list "
                         "as in shared/" + SAFER_README + ".",
        "figure_table": "abstract (no figure or table: the per-level flexion / extension and lateral-bending "
                        "curves are in the paper's supplement S2, which is not in shared/)",
        "obtained": "stated in the abstract, read from the project's literature notes (shared/notes/"
                    "literature.md, section below); the abstract itself is not in shared/, so the wording is "
                    "that of the notes. Values as stated, not measured or digitised here.",
        "as_listed": {"heading": heading, "text": text},
        "representation": {
            "stated_as": "'value' where one number is stated for a level (flexion / extension T1-T2 14 deg); "
                         "'band' where the notes give a range for a group of levels ('T2-T3 ... T11-T12 "
                         "between 6 and 8 deg on average'; lateral bending 'T1-T7 10-12 deg, T7-T12 8-9 deg'; "
                         "axial rotation 'T1-T10 10-12 deg, T10-T12 7-8 deg'). A band is NOT a per-level "
                         "value: it is read as the interval in which the averages of the group's levels lie; every level of "
                         "the group gets the same band (stated_low_deg, stated_high_deg). A span of "
                         "vertebrae 'Ta-Tb' covers the segments Ta-T(a+1) ... T(b-1)-Tb, so T1-T7 is T1-T2 ... "
                         "T6-T7 and T7-T12 is T7-T8 ... T11-T12 (no level in two groups).",
            "band_low_deg, band_high_deg": f"the comparison band: the stated band; for a stated value, value "
                                           f"+-{WILKE_ROUNDING_DEG:g} deg (ASSUMPTION: the value is rounded to whole "
                                           "degrees, as all values of the statement are; no spread is stated).",
            "one_direction_low_deg, one_direction_high_deg": "band / 2. ASSUMPTION (symmetric split): the abstract "
                "gives the full range only; no source in shared/ gives how it divides into flexion and "
                "extension (or left and right), so the project takes half in each direction. For lateral bending "
                "and axial rotation the two sides are mirror images (symmetric by anatomy); for flexion / extension the "
                "split is unknown (stated range of the flexion share: 0.3-0.7 of the full range, an engineering "
                "range without a source). Used for the linear segment law and the per-direction plausibility "
                "reference, never as data.",
        },
        "cross_check_with_axial_curves": cross,
        "units": {"moment_Nm": "Nm (pure moment, each direction)", "*_deg": "degree (full range of motion, "
                  "both directions together; one_direction_*: half of it)"},
        "sign_convention": {"source": "full ranges (magnitudes, both directions together); no signs.",
                            "project_frame": PROJECT_FRAME + " A full range compares with the model's "
                            "rotation at +7.5 Nm minus that at -7.5 Nm about the same disc-frame axis."},
        "licence": "facts stated in a published abstract (no licence needed for the numbers); "
                   "shared/notes/literature.md is project notes; the axial curves of the cross-check: "
                   + SAFER_LICENCE.format("Wilke et al. 2017 (PLoS ONE, CC-BY)"),
        "source_files": [source_entry(shared, LITERATURE)]
                        + [source_entry(shared, p) for lv in LEVELS_THORACIC for p in _wilke_files(lv)]
                        + [source_entry(shared, SAFER_README)],
        "source_files_note": "ranges.csv is read from notes/literature.md only; the axial-rotation curve files "
                             "are read for cross_check_with_axial_curves.",
        **derivation("derive_wilke2017_thoracic_rom_abstract"),
        "files": {"ranges.csv": "level,direction,moment_Nm,stated_as,stated_low_deg,stated_high_deg,band_low_deg,"
                                "band_high_deg,one_direction_low_deg,one_direction_high_deg,span,as_listed; "
                                "levels T1-T2 ... T11-T12 x flexion_extension, lateral_bending, axial_rotation; "
                                "span = the group of the statement; as_listed = the phrase of the notes "
                                "the numbers were read from."},
    }
    write_yaml(d / "provenance.yaml", prov)


# ---------------------------------------------------------------------------------------------
# Yamamoto 1989: lumbar segment moment-rotation, L1-L2..L5-S1, 2.5-10 Nm
# ---------------------------------------------------------------------------------------------
YAMAMOTO_DIR = f"{SAFER_DIR}/Yamamoto-1990-lumbar-spine/experiment_data"
YAMAMOTO_LEVELS = [("L1-L2", "L12.csv"), ("L2-L3", "L23.csv"), ("L3-L4", "L34.csv"),
                   ("L4-L5", "L45.csv"), ("L5-S1", "L5S1.csv")]
YAMAMOTO_HEADER = ["Fx", "Fy", "Ex", "Ey", "Lbx", "Lby", "Arx", "Ary"]
YAMAMOTO_CITATION = "Yamamoto I, Panjabi MM, Crisco T, Oxland T (1989) Spine 14(11):1256-1260."
# (source column prefix, direction, branch, sign applied to the source moment)
YAMAMOTO_BRANCHES = [("F", "flexion_extension", "flexion", 1.0),
                     ("E", "flexion_extension", "extension", -1.0),
                     ("Lb", "lateral_bending", "side_not_stated", 1.0),
                     ("Ar", "axial_rotation", "side_not_stated", 1.0)]


def derive_yamamoto1989_lumbar_flexibility(shared: Path, out: Path) -> None:
    """Yamamoto et al. 1989: segmental rotation at 0, 2.5, 5, 7.5, 10 Nm, L1-L2..L5-S1."""
    d = out / "yamamoto1989_lumbar_flexibility"
    rows, nonmono = [], []
    for level, fname in YAMAMOTO_LEVELS:
        head, data = _read_semicolon_table(shared / YAMAMOTO_DIR / fname)
        if head != YAMAMOTO_HEADER or len(data) != 5 or any(len(r) != 8 for r in data):
            raise ValueError(f"{fname}: unexpected layout {head}, {len(data)} rows")
        for prefix, direction, branch, msign in YAMAMOTO_BRANCHES:
            jx, jy = head.index(prefix + "x"), head.index(prefix + "y")
            rot = [float(r[jx]) for r in data]
            mom = [float(r[jy]) for r in data]
            if mom != [0.0, 2.5, 5.0, 7.5, 10.0]:
                raise ValueError(f"{fname} {prefix}: moments {mom} are not 0, 2.5, 5, 7.5, 10 Nm")
            rsign = -1.0 if branch == "extension" else 1.0
            if rot[0] != 0.0 or not all(rsign * x > 0 for x in rot[1:]):
                raise ValueError(f"{fname} {prefix}: rotation signs {rot} (extension expected "
                                 "negative, the others positive)")
            for i, (x, y) in enumerate(zip(rot, mom)):
                rows.append([level, direction, branch, str(i + 1), fmt(msign * y, 2), fmt(x, 2)])
            label = branch if direction == "flexion_extension" else direction
            for i in range(1, 4):
                if abs(rot[i + 1]) < abs(rot[i]):
                    nonmono.append(f"{level} {label}: {rot[i]:g} deg at {mom[i]:g} Nm, "
                                   f"{rot[i + 1]:g} deg at {mom[i + 1]:g} Nm (decreases)")
                elif rot[i + 1] == rot[i]:
                    nonmono.append(f"{level} {label}: the same {rot[i]:g} deg at {mom[i]:g} and "
                                   f"{mom[i + 1]:g} Nm")
    write_csv(d / "flexibility.csv",
              ["level", "direction", "branch", "point", "moment_Nm", "rotation_deg"], rows)
    prov = {
        "dataset": "yamamoto1989_lumbar_flexibility",
        "description": "Segmental rotation of L1-L2..L5-S1 in whole lumbar spines (10 spines, "
                       "25-63 y, per the catalogue README) under pure moments 0, 2.5, 5, 7.5 and "
                       "10 Nm: flexion, extension, lateral bending, axial rotation; one curve per "
                       "level and direction (how it was averaged over the spines is not stated in "
                       "the catalogue).",
        "citation": YAMAMOTO_CITATION,
        "citation_note": SAFER_CITATION_NOTE + " The catalogue folder is named 'Yamamoto-1990'; "
                                               "the paper is of 1989.",
        "figure_table": "the paper's segmental moment-rotation data; the figure or table number is "
                        "not recorded in the SAFER catalogue README.",
        "obtained": _safer_obtained("rotation values at the four load steps (two decimals)")
                    + ". Whether these were digitised from figures or transcribed from a table is "
                      "not recorded. Reformatted here (tidy long table), values "
                    "unchanged (2 decimals), extension moments given their sign (see "
                    "sign_convention).",
        "units": {"moment_Nm": "Nm (pure moment)",
                  "rotation_deg": "degree (segmental rotation; the SAFER notebook's axis label "
                                  "'Displacement [mm]' is wrong, catalogue README)",
                  "point": "1-based data row of the source file (1 = 0 Nm ... 5 = 10 Nm)"},
        "sign_convention": {
            "source": "columns Fx;Fy;Ex;Ey;Lbx;Lby;Arx;Ary = (rotation, moment) pairs for flexion, "
                      "extension, lateral bending, axial rotation. All moments are written positive "
                      "(0..10); extension rotations are negative, all others positive.",
            "kept_and_changed": "flexion_extension: flexion positive as in the source (moment and "
                                "rotation >= 0); extension rotation kept negative as in the source, "
                                "extension moment written NEGATIVE (-source value) so that moment "
                                "and rotation share the sign, as in panjabi2001_cervical_flexibility. "
                                "lateral_bending, axial_rotation: positive magnitudes as in the "
                                "source; branch 'side_not_stated' (the catalogue does not say left, "
                                "right or an average of both).",
            "project_frame": PROJECT_FRAME + " flexion_extension: rot_y = +rotation_deg, "
                             "M_y = +moment_Nm. lateral_bending / axial_rotation: side not stated, "
                             "compare magnitudes (left bending would be rot_x = -rotation_deg, left "
                             "axial rotation rot_z = +rotation_deg).",
        },
        "licence": SAFER_LICENCE.format("Yamamoto et al. 1989"),
        "source_files": [source_entry(shared, f"{YAMAMOTO_DIR}/{f}") for _, f in YAMAMOTO_LEVELS]
                        + [source_entry(shared, SAFER_README)],
        **derivation("derive_yamamoto1989_lumbar_flexibility"),
        "files": {
            "flexibility.csv": "level,direction,branch,point,moment_Nm,rotation_deg; per level "
                               "(L1-L2..L5-S1) and branch (flexion, extension, lateral bending, "
                               "axial rotation) the 5 source rows 0, 2.5, 5, 7.5, 10 Nm, including "
                               "the (0, 0) row of each branch (100 rows). Source format: "
                               "';'-separated, UTF-8 BOM, one header row.",
        },
        "notes": [
            "Not monotone / flat in the source (kept as given): " + "; ".join(nonmono) + ".",
            "Loading curves only (no unloading, no neutral zone in these files).",
        ],
    }
    write_yaml(d / "provenance.yaml", prov)


# ---------------------------------------------------------------------------------------------
# Demetropoulos 1998: whole lumbar spine (T12-L5) force-displacement / moment-rotation per specimen
# ---------------------------------------------------------------------------------------------
DEMETROPOULOS_DIR = f"{SAFER_DIR}/Demetropoulus-1988-lumbar-spine/experiment_data"
DEMETROPOULOS_CITATION = (
    "Demetropoulos CK, Yang KH, Grimm MJ, Khalil TB, King AI (1998) Mechanical properties of the "
    "cadaveric and Hybrid III lumbar spines. SAE 983160.")
# (load case, kind, project component, project sign of the positive source value or None)
DEMETROPOULOS_CASES = [
    ("compression", "force", "F_z", -1), ("tension", "force", "F_z", 1),
    ("anterior_shear", "force", "F_x", 1), ("posterior_shear", "force", "F_x", -1),
    ("lateral_shear", "force", "F_y", None),
    ("flexion", "moment", "M_y", 1), ("extension", "moment", "M_y", -1),
    ("lateral_bending", "moment", "M_x", None),
]
DEMETROPOULOS_NEAR_ZERO = 1.0  # mm / deg: negative values only allowed in this start region


def derive_demetropoulos1998_lumbar(shared: Path, out: Path) -> None:
    """Demetropoulos et al. 1998: per-specimen loading curves of whole lumbar spines, 8 load cases."""
    d = out / "demetropoulos1998_lumbar"
    fd_rows, mr_rows, case_rows, fmt_notes, shared_pts, neg_notes, back_notes = [], [], [], [], [], [], []
    peaks: dict[str, list[float]] = {}
    for case, kind, comp, sign in DEMETROPOULOS_CASES:
        path = shared / DEMETROPOULOS_DIR / f"{case}.csv"
        curves, info = _column_pairs(path, "D", "F")
        notes = []
        if info["empty_header_pairs"]:
            notes.append("header pairs without data: " + ", ".join(info["empty_header_pairs"]))
        if info["trailing_empty_header_cells"]:
            notes.append(f"{info['trailing_empty_header_cells']} trailing empty header cell "
                         "(line ends with ';')")
        if info["cells_in_scientific_notation"]:
            notes.append(f"{info['cells_in_scientific_notation']} cells in scientific notation with "
                         "3 significant digits (e.g. 2.44E-02), all in data row(s) "
                         + ", ".join(map(str, info["scientific_rows"])))
        fmt_notes.append(f"{case}.csv: {len(curves)} curves" + ("; " + "; ".join(notes) if notes else ""))
        target = fd_rows if kind == "force" else mr_rows
        xmax, ymax = [], []
        for k, pts in curves.items():
            a = np.array([(x, y) for _, x, y in pts])
            xmax.append(a[:, 0].max())
            ymax.append(a[:, 1].max())
            for i, x, y in pts:
                target.append([case, str(k), str(i), fmt(x, 4), fmt(y, 3)])
            unit_x, unit_y = ("mm", "N") if kind == "force" else ("deg", "Nm")
            neg = [(x, y) for x, y in a if x < 0 or y < 0]
            if any(x >= DEMETROPOULOS_NEAR_ZERO for x, _ in neg):
                raise ValueError(f"{case} {k}: negative value beyond the start region: {neg}")
            if neg:
                neg_notes.append(f"{case} {k}: " + ", ".join(f"({x:.4g} {unit_x}, {y:.4g} {unit_y})"
                                                             for x, y in neg))
            back = -np.diff(a[:, 0])
            if (back > 0).any():
                back_notes.append(f"{case} {k}: {int((back > 0).sum())} step(s) back, largest "
                                  f"{back.max():.4f} {unit_x}")
        keys = list(curves)
        for ia in range(len(keys)):
            for ib in range(ia + 1, len(keys)):
                sa = {(x, y) for _, x, y in curves[keys[ia]]}
                sb = {(x, y) for _, x, y in curves[keys[ib]]}
                n = len(sa & sb)
                if n >= 3:
                    shared_pts.append(f"{case} {keys[ia]}/{keys[ib]}: {n} of {len(sa)}/{len(sb)}")
        peaks[case] = ymax
        qx, ux, qy, uy = (("displacement", "mm", "force", "N") if kind == "force"
                          else ("rotation", "deg", "moment", "Nm"))
        case_rows.append([case, kind, qx, ux, qy, uy, comp, "" if sign is None else str(sign),
                          str(len(curves)), str(sum(len(p) for p in curves.values())),
                          fmt(min(xmax), 4), fmt(max(xmax), 4), fmt(min(ymax), 3), fmt(max(ymax), 3)])
    write_csv(d / "force_displacement.csv",
              ["load_case", "specimen", "point", "displacement_mm", "force_N"], fd_rows)
    write_csv(d / "moment_rotation.csv",
              ["load_case", "specimen", "point", "rotation_deg", "moment_Nm"], mr_rows)
    write_csv(d / "load_cases.csv",
              ["load_case", "kind", "x_quantity", "x_unit", "y_quantity", "y_unit", "project_component",
               "project_sign", "specimens", "points", "curve_max_x_min", "curve_max_x_max",
               "curve_max_y_min", "curve_max_y_max"], case_rows)
    cases = {r[0]: r for r in case_rows}
    prov = {
        "dataset": "demetropoulos1998_lumbar",
        "description": "Per-specimen loading curves of cadaveric whole lumbar spines (T12-L5, per "
                       "the catalogue README) in compression, tension, anterior, posterior and "
                       "lateral shear (force-displacement) and flexion, extension, lateral bending "
                       "(moment-rotation).",
        "citation": DEMETROPOULOS_CITATION,
        "citation_note": SAFER_CITATION_NOTE + " The catalogue folder is named "
                                               "'Demetropoulus-1988' (sic); the paper is of 1998.",
        "figure_table": "the paper's per-specimen load-displacement figures; figure numbers are not "
                        "recorded in the SAFER catalogue README.",
        "obtained": _safer_obtained("per-specimen curves") + ". Reformatted here (tidy "
                    "long tables), no resampling, no sorting; displacement / rotation rounded to "
                    "1e-4, force / moment to 1e-3 (the source has up to 10 significant digits; a "
                    "few cells only 3, see source_format).",
        "units": {"displacement_mm": "mm", "force_N": "N", "rotation_deg": "degree",
                  "moment_Nm": "Nm (as stated in the catalogue README; see notes on the magnitudes)",
                  "specimen": "k of the source column pair Dk;Fk",
                  "point": "1-based data row of the source file",
                  "load_cases.csv curve_max_x_*, curve_max_y_*": "in x_unit / y_unit of the row: the "
                                                                 "smallest and largest over the "
                                                                 "curves of each curve's maximum "
                                                                 "displacement (rotation) and force "
                                                                 "(moment)"},
        "sign_convention": {
            "source": "magnitudes: in all 8 files displacement / rotation and force / moment are "
                      "positive in the direction of the load case (negative values occur only below "
                      f"{DEMETROPOULOS_NEAR_ZERO:g} mm / deg, near the start: negative_values). The catalogue "
                      "README says the SAFER notebook plots -D, -F for compression and posterior "
                      "shear: that is a sign change for plotting against the SAFER model's output, "
                      "not a property of the data, which carry no signs; not applied here.",
            "kept": "source values kept as positive magnitudes in the loading direction.",
            "project_frame": PROJECT_FRAME + " load_cases.csv gives, per load case, the project "
                             "component and project_sign: project value = project_sign x source "
                             "value for both the load and the displacement / rotation (compression "
                             "-1 on F_z and z, tension +1, anterior shear +1 on F_x and x, posterior "
                             "shear -1, flexion +1 on M_y and rot_y, extension -1). Lateral shear "
                             "and lateral bending: the side is not stated (project_sign empty); "
                             "compare magnitudes.",
        },
        "licence": SAFER_LICENCE.format("Demetropoulos et al. 1998"),
        "source_files": [source_entry(shared, f"{DEMETROPOULOS_DIR}/{c}.csv")
                         for c, _, _, _ in DEMETROPOULOS_CASES] + [source_entry(shared, SAFER_README)],
        **derivation("derive_demetropoulos1998_lumbar"),
        "files": {
            "force_displacement.csv": "load_case,specimen,point,displacement_mm,force_N; compression, "
                                      "tension, anterior_shear, posterior_shear, lateral_shear; one "
                                      "row per digitised point in source order.",
            "moment_rotation.csv": "load_case,specimen,point,rotation_deg,moment_Nm; flexion, "
                                   "extension, lateral_bending; one row per digitised point in "
                                   "source order.",
            "load_cases.csv": "load_case,kind,x_quantity,x_unit,y_quantity,y_unit,project_component,"
                              "project_sign,specimens,points,curve_max_x_min,curve_max_x_max,"
                              "curve_max_y_min,curve_max_y_max: the sign mapping to the project "
                              "frame and per-case counts / ranges.",
        },
        "source_format": ["';'-separated, UTF-8 BOM, one header row 'D1;F1;...'; columns of "
                          "different length (blank cells after a curve's end)."] + fmt_notes,
        "specimens": "k is the column-pair index within one file; whether the same k is the same "
                     "spine in different load cases is not stated in shared/, nor whether any curve "
                     "is of the Hybrid III lumbar spine (the paper tested both): the catalogue "
                     "README calls them 'specimen curves'.",
        "negative_values": neg_notes,
        "displacement_steps_back": back_notes or ["none"],
        "identical_points_between_curves": {
            "note": "pairs of curves of one load case sharing 3 or more identical (D, F) points "
                    "(digitised where the curves overlap, or copied); kept as in the source",
            "pairs": shared_pts},
        "notes": [
            "Curves do not all rise monotonically: the force / moment falls back in places "
            "(digitising noise and drops), kept as given.",
            "Magnitudes not checked against the paper (not in shared/): per-curve peak moments "
            + ", ".join(f"{c} {cases[c][12]}-{cases[c][13]} Nm (end rotations {cases[c][10]}-"
                        f"{cases[c][11]} deg)" for c in ("flexion", "extension", "lateral_bending"))
            + ": at similar end rotations the median peak moment in extension is "
            f"{np.median(peaks['extension']) / np.median(peaks['flexion']):.0f} times and in "
            f"lateral bending {np.median(peaks['lateral_bending']) / np.median(peaks['flexion']):.0f} "
            "times that in flexion. The unit (Nm) is that of the catalogue README; whether the "
            "moment axes of the three bending files share one unit cannot be decided from shared/. "
            "Use with care.",
        ],
    }
    write_yaml(d / "provenance.yaml", prov)


# ---------------------------------------------------------------------------------------------
# Nightingale 2007: cervical flexion / extension O-C2, C4-C5, C6-C7 to 3.5 Nm (mean, +-1 SD)
# ---------------------------------------------------------------------------------------------
NIGHTINGALE_FILE = f"{SAFER_DIR}/Nightingale-2007-cervical-spine/test.csv"
NIGHTINGALE_CITATION = (
    "Nightingale RW, Carol Chancey V, Ottaviano D, Luck JF, Tran L, Prange M, Myers BS (2007) "
    "Flexion and extension structural properties and strengths for male cervical spine segments. "
    "J Biomech 40(3):535-542.")
NIGHTINGALE_SEGMENTS = {"OC2": "O-C2", "C45": "C4-C5", "C67": "C6-C7"}
NIGHTINGALE_MODES = {"FLEX": ("flexion", 1.0), "EXT": ("extension", -1.0)}
NIGHTINGALE_STEP_NM = 0.5
NIGHTINGALE_STEPS = 8  # 0, 0.5, ..., 3.5 Nm
NIGHTINGALE_ZERO_STEP_MAX_NM = 0.05  # the digitised first row lies this close to 0 Nm


def read_nightingale_csv(path: Path) -> dict[tuple[str, str, str], np.ndarray]:
    """``{(mode, segment, curve): array[[M_Nm, R_deg], ...]}`` from the SAFER Nightingale file.

    Three header rows (mode FLEX / EXT; curve OC2A, OC2U, OC2L, ...; quantity M / R), then one
    row per nominal 0.5 Nm load step. A = mean, U / L = mean +1 / -1 SD of the signed rotation.
    """
    lines = [ln for ln in path.read_text(encoding="utf-8-sig").splitlines() if ln.strip()]
    if len(lines) != 3 + NIGHTINGALE_STEPS:
        raise ValueError(f"{path}: expected 3 header rows and {NIGHTINGALE_STEPS} data rows, "
                         f"found {len(lines)} lines")
    modes, curves, quantities = ([c.strip() for c in ln.split(";")] for ln in lines[:3])
    data = np.array([[float(c) for c in ln.split(";")] for ln in lines[3:]])
    if not (len(modes) == len(curves) == len(quantities) == data.shape[1]):
        raise ValueError(f"{path}: header rows and data rows differ in length")
    out = {}
    for j in range(0, len(modes), 2):
        key = (modes[j], curves[j][:3], curves[j][3:])
        if (modes[j + 1], curves[j + 1]) != (modes[j], curves[j]) or quantities[j:j + 2] != ["M", "R"] \
                or modes[j] not in NIGHTINGALE_MODES or key[1] not in NIGHTINGALE_SEGMENTS \
                or key[2] not in ("A", "U", "L"):
            raise ValueError(f"{path}: unexpected header at column {j + 1}: {modes[j:j + 2]} "
                             f"{curves[j:j + 2]} {quantities[j:j + 2]} (expected FLEX/EXT, OC2/C45/C67 "
                             "+ A/U/L, M;R)")
        if key in out:
            raise ValueError(f"{path}: curve {key} appears twice")
        out[key] = data[:, j:j + 2]
    if len(out) != 2 * 3 * 3:
        raise ValueError(f"{path}: {len(out)} curves, expected 18")
    return out


def nightingale_rotation_at_step(curve: np.ndarray, step: int, sign: float) -> float:
    """Rotation [deg, source signs] of one digitised curve at the nominal moment of ``step``.

    Step 0 (0 Nm): the digitised first row as is (it lies within 0.05 Nm of zero; extrapolating
    the steep first interval to 0 Nm would invent a rotation). Steps 1..7: linear interpolation in
    the curve's own digitised moments (they lie within 0.09 Nm of the nominal ones), linear
    extrapolation from the two outermost rows beyond the last digitised moment.
    """
    if step == 0:
        return float(curve[0, 1])
    return rotation_at_moment(sign * curve[:, 0], curve[:, 1], step * NIGHTINGALE_STEP_NM)


def nightingale_tidy_rows(shared: Path) -> list[dict]:
    """One row per segment, direction and nominal step: mean, lower, upper rotation [deg]."""
    curves = read_nightingale_csv(shared / NIGHTINGALE_FILE)
    rows = []
    for code, segment in NIGHTINGALE_SEGMENTS.items():
        for mode, (direction, sign) in NIGHTINGALE_MODES.items():
            for step in range(NIGHTINGALE_STEPS):
                values, digitised = {}, {}
                for kind in ("A", "U", "L"):
                    curve = curves[(mode, code, kind)]
                    moment = curve[step, 0]
                    if step == 0 and abs(moment) > NIGHTINGALE_ZERO_STEP_MAX_NM:
                        raise ValueError(f"{NIGHTINGALE_FILE}: {mode} {code}{kind} first row at {moment} Nm, "
                                         f"expected within {NIGHTINGALE_ZERO_STEP_MAX_NM} Nm of 0")
                    if step > 0 and not (sign * moment > 0 and abs(abs(moment) - step * NIGHTINGALE_STEP_NM) < 0.1):
                        raise ValueError(f"{NIGHTINGALE_FILE}: {mode} {code}{kind} row {step + 1} at {moment} Nm, "
                                         f"expected {sign * step * NIGHTINGALE_STEP_NM} Nm within 0.1 Nm")
                    values[kind] = nightingale_rotation_at_step(curve, step, sign)
                    digitised[kind] = moment
                # the signed rotation: L = mean - SD, U = mean + SD (for extension L is the larger extension)
                lower, upper = min(values["L"], values["U"]), max(values["L"], values["U"])
                rows.append({"segment": segment, "direction": direction, "step": step,
                             "moment_Nm": sign * step * NIGHTINGALE_STEP_NM, "mean_rotation_deg": values["A"],
                             "lower_rotation_deg": lower, "upper_rotation_deg": upper,
                             "sd_deg": 0.5 * (upper - lower), "digitised_moment_mean_Nm": digitised["A"]})
    return rows


def derive_nightingale2007_cervical_flexibility(shared: Path, out: Path) -> None:
    """Nightingale et al. 2007: O-C2, C4-C5, C6-C7 flexion / extension, mean +-1 SD, 0-3.5 Nm."""
    d = out / "nightingale2007_cervical_flexibility"
    rows = nightingale_tidy_rows(shared)
    write_csv(d / "flexibility.csv",
              ["segment", "direction", "step", "moment_Nm", "mean_rotation_deg", "lower_rotation_deg",
               "upper_rotation_deg", "sd_deg", "digitised_moment_mean_Nm"],
              [[r["segment"], r["direction"], str(r["step"]), fmt(r["moment_Nm"], 1),
                fmt(r["mean_rotation_deg"], 3), fmt(r["lower_rotation_deg"], 3), fmt(r["upper_rotation_deg"], 3),
                fmt(r["sd_deg"], 3), fmt(r["digitised_moment_mean_Nm"], 4)] for r in rows])
    end = {(r["segment"], r["direction"]): r for r in rows if r["step"] == NIGHTINGALE_STEPS - 1}
    prov = {
        "dataset": "nightingale2007_cervical_flexibility",
        "description": "Quasi-static pure-moment flexion and extension of isolated male cervical "
                       "segments O-C2 (occiput to C2: C0-C1 and C1-C2 together), C4-C5 and C6-C7 "
                       "from 0 to 3.5 Nm in 0.5 Nm steps: mean rotation and mean -1 SD / +1 SD.",
        "citation": NIGHTINGALE_CITATION,
        "citation_note": SAFER_CITATION_NOTE,
        "figure_table": "the paper's flexion and extension moment-rotation corridors; the figure "
                        "number is not recorded in the SAFER catalogue README.",
        "obtained": _safer_obtained("mean and mean +-1 SD curves (A, U, L), one digitised row per "
                                    "nominal 0.5 Nm step")
                    + ". Resampled here at the nominal moments (see files), rounded to 1e-3 deg. "
                      "The SAFER notebook's hard-coded range-of-motion numbers do not match these "
                      "curves (catalogue README); the curves are used.",
        "units": {"moment_Nm": "Nm (nominal pure moment of the load step)", "step": "0..7 (moment = "
                  "step x 0.5 Nm, signed)", "mean_rotation_deg": "degree", "lower_rotation_deg": "degree",
                  "upper_rotation_deg": "degree", "sd_deg": "degree",
                  "digitised_moment_mean_Nm": "Nm (digitised moment of the mean curve's row, signed)"},
        "sign_convention": {
            "source": "flexion positive, extension negative for both moment and rotation (catalogue "
                      "README); U / L = mean +1 / -1 SD of the signed rotation.",
            "kept": "source signs kept: flexion rows moment_Nm >= 0, rotations >= 0; extension rows "
                    "moment_Nm <= 0, rotations <= 0. lower_rotation_deg <= mean_rotation_deg <= "
                    "upper_rotation_deg always (for extension lower is the L curve, the larger "
                    "extension).",
            "project_frame": PROJECT_FRAME + " Flexion / extension: project rot_y = +rotation, "
                             "M_y = +moment_Nm (same signs as Panjabi 2001 flexion_extension).",
        },
        "licence": SAFER_LICENCE.format("Nightingale et al. 2007"),
        "source_files": [source_entry(shared, NIGHTINGALE_FILE), source_entry(shared, SAFER_README)],
        **derivation("derive_nightingale2007_cervical_flexibility"),
        "files": {
            "flexibility.csv": "segment,direction,step,moment_Nm,mean_rotation_deg,lower_rotation_deg,"
                               "upper_rotation_deg,sd_deg,digitised_moment_mean_Nm; 3 segments x 2 "
                               "directions x 8 steps (48 rows). Step 0: each curve's first digitised row "
                               f"as is (within {NIGHTINGALE_ZERO_STEP_MAX_NM} Nm of zero). Steps 1-7: each of "
                               "the A, U, L curves linearly interpolated at the nominal moment in its own "
                               "digitised moments (they lie within 0.1 Nm of the nominal ones), linearly "
                               "extrapolated from its two outermost rows where its last digitised moment is "
                               "short of 3.5 Nm. sd_deg = (upper - lower) / 2.",
        },
        "end_of_test_3p5Nm": [f"{seg} {direction}: {fmt(r['mean_rotation_deg'], 2)} deg "
                              f"({fmt(r['lower_rotation_deg'], 2)} to {fmt(r['upper_rotation_deg'], 2)})"
                              for (seg, direction), r in end.items()],
        "notes": [
            "The curves start at zero rotation at zero moment: rotations are measured from the "
            "unloaded specimen, no neutral-zone (unloading) branch. Panjabi 2001 loading branches "
            "(reference_data/panjabi2001_cervical_flexibility) start from the end of the neutral "
            "zone, so the two data sets differ most near zero load (see report/calibration.md).",
            "Mean and SD are those of the source's A / U / L curves; the number of specimens per "
            "segment is not recorded in shared/.",
        ],
    }
    write_yaml(d / "provenance.yaml", prov)


# =============================================================================================
DATASETS = [
    derive_panjabi2001_cervical_flexibility,
    derive_panjabi2001_abstract,
    derive_moroney1988_segment_loads,
    derive_ivancic2008_capsular_laxity,
    derive_yale_benchtop_peaks,
    derive_mattucci2015_ligaments,
    derive_paper_table1,
    derive_paper_findings,
    derive_nbdl15g_frontal,
    derive_nbdl8g_frontal,
    derive_panjabi1976_thoracic_axial,
    derive_wilke2017_thoracic_axial_rotation,
    derive_wilke2017_thoracic_rom_abstract,
    derive_yamamoto1989_lumbar_flexibility,
    derive_demetropoulos1998_lumbar,
    derive_nightingale2007_cervical_flexibility,
]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--shared", type=Path, default=REPO.parent / "shared",
                    help="the shared/ folder (default: <repo>/../shared)")
    ap.add_argument("--out", type=Path, default=REPO / "reference_data",
                    help="output folder (default: <repo>/reference_data)")
    args = ap.parse_args(argv)
    shared = args.shared.resolve()
    if not (shared / "reference_sources").is_dir():
        print(f"error: {shared}/reference_sources not found (use --shared PATH)", file=sys.stderr)
        return 2
    for fn in DATASETS:
        fn(shared, args.out)
        print(f"{fn.__name__}: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
