"""Posterior bony contacts (spine_model/model/data/bony_contacts.csv, derivation/bony_contacts.py).

Table checks read the committed files; the reproduction test needs ../shared and is skipped without
it. The model checks build two-vertebra segments: the contacts must stiffen extension beyond the
measured +/-1 Nm range, leave flexion untouched and stay symmetric.
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from spine_model import REPO
from derivation import bony_contacts

from spine_model.mbs.builder import BuildOptions, build
from spine_model.model.definition import bony_contact_definitions
from spine_model.model.parameters import DATA_DIR, ModelParameterError, read_bony_contacts, resolve_model
from spine_model.mbs.simulate import facet_closures, relative_rotations, run_static
from numeric_compare import DERIVED_TABLES, assert_files_match

DERIVATION = "derivation.bony_contacts"
SHARED = REPO.parent / "shared"
HAVE_SOURCES = (SHARED / "reference_sources" / "opensim_HYOID_Mortensen2018_neck").is_dir()
LEVELS = ["C0-C1", "C1-C2", "C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7", "C7-T1"]



@pytest.fixture(scope="module")
def table() -> pd.DataFrame:
    return pd.read_csv(DATA_DIR / "bony_contacts.csv")


@pytest.mark.slow
@pytest.mark.skipif(not HAVE_SOURCES, reason="../shared/reference_sources not available")
def test_script_reproduces_committed_tables(tmp_path):
    subprocess.run([sys.executable, "-m", DERIVATION, "--shared", str(SHARED), "--out", str(tmp_path), "--quiet"],
                   check=True, cwd=REPO, timeout=600)
    for name in ("bony_contacts.csv", "bony_contacts_provenance.yaml"):
        assert_files_match(tmp_path / name, DATA_DIR / name, DERIVED_TABLES)


def test_every_cervical_level_has_a_symmetric_contact(table):
    assert sorted(table["level"].unique()) == LEVELS
    for level, rows in table.groupby("level"):
        sides = sorted(rows["side"])
        assert sides in (["centre"], ["left", "right"]), level
        if sides == ["centre"]:
            row = rows.iloc[0]
            assert row["y_m"] == 0.0 and row["normal_y"] == 0.0, level
        else:
            left, right = (rows[rows["side"] == s].iloc[0] for s in ("left", "right"))
            assert left["y_m"] > 0 and right["y_m"] == -left["y_m"], level
            assert right["normal_y"] == -left["normal_y"] and right["gap_m"] == left["gap_m"], level
            for column in ("x_m", "z_m", "normal_x", "normal_z"):
                assert right[column] == left[column], (level, column)


def test_contacts_are_posterior_with_unit_normals_and_open_gaps(table, model):
    normals = table[["normal_x", "normal_y", "normal_z"]].to_numpy()
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-6)
    assert (table["gap_m"] > 0).all() and (table["gap_m"] < 0.02).all()
    script = bony_contacts
    for row in table.itertuples():
        centre = script.rotation_centre(model, row.level)
        assert row.x_m < centre[0] - 0.005, row.level  # posterior elements


def test_gap_is_the_closure_at_the_engagement_angle_and_never_inside_the_measured_range(table, model):
    """gap = rigid-rotation closure at max(mesh contact angle, largest measured extension): the
    contact cannot stop a segment before the extension Nightingale 2007 measured under 3.5 Nm (C4-C5,
    C6-C7; neighbours: Panjabi 2001 at -1 Nm plus the neighbour's increment), nor before Panjabi's."""
    script = bony_contacts
    rom = pd.read_csv(REPO / script.PANJABI_ROM)
    nightingale = pd.read_csv(REPO / script.NIGHTINGALE)
    end = nightingale[nightingale["moment_Nm"] == -3.5].set_index("segment")["mean_rotation_deg"]
    at_1Nm = nightingale[nightingale["moment_Nm"] == -1.0].set_index("segment")["mean_rotation_deg"]
    increment = {segment: at_1Nm[segment] - end[segment] for segment in end.index}  # > 0, deg
    for row in table.itertuples():
        centre = script.rotation_centre(model, row.level)
        point, normal = np.array([row.x_m, row.y_m, row.z_m]), np.array([row.normal_x, row.normal_y, row.normal_z])
        source_level = "C6-C7" if row.level == "C7-T1" else row.level
        panjabi = -rom[(rom["level"] == source_level) & (rom["direction"] == "flexion_extension")][
            "rotation_at_minus_1Nm_deg"].iloc[0]
        if source_level in end.index:
            measured = -end[source_level]
        elif source_level in ("C2-C3", "C3-C4"):
            measured = panjabi + increment["C4-C5"]
        elif source_level == "C5-C6":
            measured = panjabi + 0.5 * (increment["C4-C5"] + increment["C6-C7"])
        else:  # C0-C1, C1-C2: a share of the O-C2 increment
            measured = row.reference_extension_deg
            assert panjabi < measured < panjabi + increment["O-C2"], row.level
        assert measured >= panjabi - 1e-9, row.level
        assert row.reference_extension_deg == pytest.approx(measured, abs=1e-3)
        assert row.engagement_angle_deg == pytest.approx(max(row.mesh_contact_angle_deg, measured), abs=1e-3)
        # the table writes the engagement angle to 1e-3 deg: 1.7e-5 rad x a lever arm below 60 mm = 1e-6 m
        assert row.gap_m == pytest.approx(script.closure(point, normal, centre, row.engagement_angle_deg), abs=1e-6)
        assert script.closure(point, normal, centre, measured) <= row.gap_m + 1e-6, row.level
        # closing in extension, opening in flexion
        assert script.closure(point, normal, centre, 10.0) > 0 > script.closure(point, normal, centre, -10.0)


def _segment(model, level: str, moment_Nm: float):
    upper, lower = level.split("-")
    vector = np.array([0.0, moment_Nm, 0.0])  # +y = flexion
    built = build(model, BuildOptions(bodies=[upper, lower], fixed_body=lower,
                                      body_torques={upper: (lambda factor, v=vector: factor * v)}))
    result = run_static(built, 12, context=f"{level} {moment_Nm} Nm")
    rotation = np.degrees(relative_rotations(result["rotations"], upper, lower)[-1, 1])
    penetration = max((closure[-1] - contact.gap for contact, closure in
                       facet_closures(built, result["positions"], result["rotations"], built.bony_contacts)),
                      default=float("nan"))
    return rotation, penetration, built


@pytest.fixture(scope="module")
def without_contacts():
    return resolve_model({"bony_contact.extra_gap": 0.05})


@pytest.mark.parametrize("level", ["C3-C4", "C5-C6"])
def test_contact_stops_extension_beyond_the_measured_range_and_leaves_flexion_alone(model, without_contacts, level):
    # within +/-1 Nm (the calibration range) the contact is not engaged, or only just
    rotation_1, penetration_1, built = _segment(model, level, -1.0)
    assert len(built.bony_contacts) == 1 and penetration_1 < 0.5e-3
    # at 10 Nm extension (beyond the Nightingale 2007 range, 3.5 Nm, where the clearance is set) bone
    # presses on bone and the segment is stiffer than without the contact
    rotation_6, penetration_6, _ = _segment(model, level, -10.0)
    free_6, free_penetration, free_built = _segment(without_contacts, level, -10.0)
    assert penetration_6 > 0 and free_penetration < 0
    assert rotation_6 < 0 and abs(rotation_6) < abs(free_6) - 0.5
    # flexion: the contact opens, the response is the same with or without it
    flexion, flexion_penetration, _ = _segment(model, level, 3.0)
    free_flexion, _, _ = _segment(without_contacts, level, 3.0)
    # two Newton solves of different systems: equal to the static solver's goal (residual 1e-8 Nm over a
    # segment stiffness above 0.5 Nm/rad: ~1e-6 deg); 1e-5 deg is far below an engaged contact's effect
    assert flexion_penetration < 0 and flexion == pytest.approx(free_flexion, abs=1e-5)


def test_bony_contacts_only_between_bodies_of_the_model(model):
    assert {c.level for c in bony_contact_definitions(model, ["C4-C5"])} == {"C4-C5"}
    assert bony_contact_definitions(model, ["T1-T2"]) == []
    built = build(model, BuildOptions(bodies=["C4", "C5"], fixed_body="C5", ligaments=False))
    assert built.bony_contacts == []  # ligaments=False: discs and articulations only


@pytest.mark.parametrize("edit, message", [
    (lambda t: t.drop(columns=["gap_m"]), "missing columns"),
    (lambda t: t.assign(normal_x=t["normal_x"] * 2), "line 2: normal_x/y/z must be a unit vector"),
    (lambda t: t.assign(gap_m=-t["gap_m"]), "line 2: gap_m must be >= 0"),
    (lambda t: pd.concat([t, t.iloc[:1]]), "duplicate (level, side)"),
])
def test_bad_contact_table_is_rejected_naming_file_and_line(tmp_path, table, edit, message):
    path = tmp_path / "bony_contacts.csv"
    edit(table).to_csv(path, index=False)
    with pytest.raises(ModelParameterError, match=rf"bony_contacts\.csv.*{__import__('re').escape(message)}"):
        read_bony_contacts(path)
