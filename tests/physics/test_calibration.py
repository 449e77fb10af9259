"""Calibration to Panjabi 2001 (+-1 Nm) and Nightingale 2007 (to 3.5 Nm): the committed model
reproduces the curves within the stated bands."""
import numpy as np
import pandas as pd
import pytest

from spine_model.calibration.cervical import (NIGHTINGALE, REFERENCE, articulation_nodes, calibration_check,
                                              load_nightingale, load_reference, nightingale_check,
                                              upper_cervical_shares)
from spine_model.laws.tissue import check_articulation_nodes
from spine_model.cases.config import REPO, load_config
from spine_model.model.parameters import DATA_DIR

BAND = load_config(REPO / "config" / "config.yaml")["tolerances"]["calibration_rom_error_deg"]


@pytest.fixture(scope="module")
def errors(model):
    _, table = calibration_check(model, REPO / REFERENCE, load_steps=12)
    return table


def test_every_level_and_direction_is_checked(errors):
    assert len(errors) == 7 * 3


@pytest.mark.parametrize("level", ["C0-C1", "C1-C2"])
def test_upper_cervical_laws_reproduce_the_curves(errors, level):
    """The articulation laws are identified from the curves: flexion-extension as measured (only
    coupling errors remain); lateral bending and axial rotation symmetric, so the model's ROM is
    the mean of the measured left and right ROM (error = half their difference, opposite signs)."""
    rows = errors[errors["level"] == level].set_index("direction")
    # flexion-extension: within +-1 Nm as measured (the Nightingale node lies beyond 1 Nm)
    assert rows.loc["flexion_extension", "rms_error_deg"] < 0.1
    for direction in ("lateral_bending", "axial_rotation"):
        row = rows.loc[direction]
        assert row["model_rom_pos_deg"] == pytest.approx(-row["model_rom_neg_deg"], abs=0.05)
        half_difference = 0.5 * (row["reference_rom_pos_deg"] + row["reference_rom_neg_deg"])
        assert row["rom_error_pos_deg"] == pytest.approx(-half_difference, abs=0.1)
        assert row["rom_error_neg_deg"] == pytest.approx(-half_difference, abs=0.1)


def test_sagittal_fit_of_the_disc_levels(errors):
    rows = errors[(errors["direction"] == "flexion_extension") & ~errors["level"].isin(["C0-C1", "C1-C2"])]
    assert rows["rms_error_deg"].max() < 0.5, rows


def test_range_of_motion_within_the_band_where_the_model_can_follow(errors):
    """ROM at +/-1 Nm within the config band (1.5 deg), except the known lateral-bending asymmetry.

    Linear symmetric discs give equal left and right bending; Panjabi's curves are asymmetric by
    up to 2.2 deg (C2-C3), so the negative lateral-bending ROM of C2-C3..C4-C5 is exempt and
    checked against a wider, stated bound instead. The symmetric upper cervical laws are checked
    in test_upper_cervical_laws_reproduce_the_curves.
    """
    for _, row in errors[~errors["level"].isin(["C0-C1", "C1-C2"])].iterrows():
        for sign in ("pos", "neg"):
            error = row[f"rom_error_{sign}_deg"]
            if row["direction"] == "lateral_bending":
                assert abs(error) < 2.5, (row["level"], sign, error)
            else:
                assert BAND["lower"] <= error <= BAND["upper"], (row["level"], row["direction"], sign, error)


def test_articulation_nodes_are_the_panjabi_loading_branches():
    """The (symmetrised) Panjabi branches, plus beyond 1 Nm of flexion-extension: in flexion one
    fitted node at 3.5 Nm, in extension (the side where the data sets conflict at 1 Nm) one node per
    Nightingale step 1.5 ... 3.5 Nm at Nightingale's mean O-C2 increment from 1 Nm; either way the
    distance beyond the outermost Panjabi node is split between the levels by upper_cervical_shares."""
    from spine_model.calibration.cervical import nightingale_conflicts, nightingale_increments
    reference = load_reference(REPO / REFERENCE)
    nightingale = load_nightingale(REPO / NIGHTINGALE)
    assert nightingale_conflicts(reference, nightingale) == {"flexion": False, "extension": True}
    committed = pd.read_csv(DATA_DIR / "articulation_nodes.csv", comment="#")
    derived = articulation_nodes(reference)
    beyond = (committed["axis"] == "y") & (committed["moment_Nm"].abs() >= 1.5 - 1e-9)
    assert beyond.sum() == 2 * (1 + 5)  # two levels x (one flexion node + five extension nodes)
    columns = ["level", "axis", "angle_rad", "moment_Nm"]
    pd.testing.assert_frame_equal(committed.loc[~beyond, columns].reset_index(drop=True),
                                  derived[columns].reset_index(drop=True), check_dtype=False, rtol=1e-7)
    shares = upper_cervical_shares(reference)
    extension_increments = np.array([increment for _, increment in nightingale_increments(nightingale, "extension")])
    for side, sign in (("flexion", 1.0), ("extension", -1.0)):
        increments = []
        for level in ("C0-C1", "C1-C2"):
            nodes = committed[(committed["level"] == level) & (committed["axis"] == "y")
                              & (np.sign(committed["moment_Nm"]) == sign)].sort_values("moment_Nm", key=np.abs)
            outermost_panjabi = nodes[nodes["moment_Nm"].abs() < 1.5 - 1e-9]["angle_rad"].iloc[-1]
            added = nodes[nodes["moment_Nm"].abs() >= 1.5 - 1e-9]["angle_rad"].to_numpy()
            increments.append(sign * (added - outermost_panjabi) / shares[side][level])
        # one O-C2 increment per node, split by the shares (rounding of the node table: 1e-8 rad)
        assert increments[0] == pytest.approx(increments[1], rel=1e-4) and np.all(increments[0] > 0)
        if side == "extension":
            assert increments[0] == pytest.approx(extension_increments, rel=1e-5)
    for (level, axis), group in committed.groupby(["level", "axis"]):
        group = group.sort_values("angle_rad")
        check_articulation_nodes(group["angle_rad"], group["moment_Nm"], f"{level} {axis}")


def test_upper_cervical_shares_split_the_o_c2_increment():
    shares = upper_cervical_shares(load_reference(REPO / REFERENCE))
    for side in ("flexion", "extension"):
        assert set(shares[side]) == {"C0-C1", "C1-C2"}
        assert all(0.0 < v < 1.0 for v in shares[side].values())
        assert sum(shares[side].values()) == pytest.approx(1.0, abs=1e-12)


@pytest.fixture(scope="module")
def nightingale_errors(model):
    _, table = nightingale_check(model, REPO / NIGHTINGALE, load_steps=12)
    return table.set_index(["segment", "direction"])


O_C2_EXTENSION = ("O-C2", "extension")  # the data conflict (see the tests below): known miss


def _conflict_offset_deg() -> float:
    """Panjabi's O-C2 extension at -1 Nm minus Nightingale's mean at -1 Nm [deg] (about -13)."""
    from spine_model.calibration.cervical import CONFLICT_MOMENT, panjabi_oc2_rotation
    nightingale = load_nightingale(REPO / NIGHTINGALE)
    at_1Nm = nightingale[(nightingale["segment"] == "O-C2") & (nightingale["moment_Nm"] == -CONFLICT_MOMENT)].iloc[0]
    return panjabi_oc2_rotation(load_reference(REPO / REFERENCE), "extension") - at_1Nm["mean_rotation_deg"]


def test_nightingale_rotation_at_3p5Nm_within_one_sd(nightingale_errors):
    """Calibration target (issue 11): every Nightingale 2007 mean rotation at 3.5 Nm within +-1 SD,
    except O-C2 extension: Panjabi's O-C2 extension at 1 Nm already lies beyond Nightingale's -1 SD,
    and the law keeps Panjabi's rotation there and Nightingale's increments beyond it; so the model
    misses Nightingale's mean at 3.5 Nm by the offset of the two data sets at 1 Nm (within the
    Panjabi band), not by a fit error."""
    assert len(nightingale_errors) == 6
    for key, row in nightingale_errors.iterrows():
        if key == O_C2_EXTENSION:
            assert row["model_rotation_deg"] < row["lower_rotation_deg"]
            assert row["model_rotation_deg"] - row["mean_rotation_deg"] == pytest.approx(
                _conflict_offset_deg(), abs=BAND["upper"])
        else:
            assert row["lower_rotation_deg"] <= row["model_rotation_deg"] <= row["upper_rotation_deg"], key


def test_nightingale_rms_within_one_sd_except_the_o_c2_extension_conflict(nightingale_errors):
    """RMS error over the 0.5 Nm steps within the mean SD, except O-C2 extension (see above), where it
    is the conflict offset of the two data sets at 1 Nm, within 2 deg."""
    for key, row in nightingale_errors.iterrows():
        if key == O_C2_EXTENSION:
            assert row["rms_error_deg"] == pytest.approx(abs(_conflict_offset_deg()), abs=2.0), key
        else:
            assert row["rms_error_deg"] <= row["mean_sd_deg"], key


def test_o_c2_extension_beyond_1Nm_has_nightingales_stiffness(model):
    """On the conflict side the law takes Nightingale's increments from 1 Nm (identified, not fitted):
    the model's O-C2 rotation from -1 Nm to each step to -3.5 Nm equals Nightingale's mean increment
    (measured within 0.01 deg; the tolerance allows for the load-step interpolation). Before, the fit to
    the absolute values ran to its 0.1 deg bound: a wall that the head hit at 8.5 g."""
    from spine_model.calibration.cervical import model_rotations, nightingale_targets
    targets = nightingale_targets(load_nightingale(REPO / NIGHTINGALE), "O-C2", "extension")
    moments = targets["moment_Nm"].to_numpy()
    rotation = model_rotations(model, "C0-C2", "flexion_extension", moments, 36)
    at_1Nm = int(np.argmin(np.abs(moments + 1.0)))
    beyond = np.abs(moments) > 1.0 + 1e-9
    measured = targets["mean_rotation_deg"].to_numpy()
    assert rotation[beyond] - rotation[at_1Nm] == pytest.approx(measured[beyond] - measured[at_1Nm], abs=0.25)


def test_panjabi_and_nightingale_disagree_on_o_c2_extension_at_1Nm():
    """The data conflict behind the O-C2 extension miss: Panjabi's C0-C1 + C1-C2 extension at -1 Nm lies
    beyond Nightingale's mean - 1 SD at -1 Nm by more than twice the Panjabi band (both levels at the
    band's edge still miss)."""
    rom = pd.read_csv(REPO / "reference_data/panjabi2001_cervical_flexibility/rom_1Nm.csv")
    fe = rom[rom["direction"] == "flexion_extension"].set_index("level")["rotation_at_minus_1Nm_deg"]
    nightingale = load_nightingale(REPO / NIGHTINGALE)
    at_1Nm = nightingale[(nightingale["segment"] == "O-C2") & (nightingale["moment_Nm"] == -1.0)].iloc[0]
    panjabi_oc2 = fe["C0-C1"] + fe["C1-C2"]
    assert panjabi_oc2 + 2 * BAND["upper"] < at_1Nm["lower_rotation_deg"]


def test_panjabi_pass_rate_at_least_90_percent(errors):
    """Issue 11 target: at least 90 % of the Panjabi rows (ROM at +1 / -1 Nm and RMS, 7 levels x 3
    directions) within the band."""
    values = errors[["rom_error_pos_deg", "rom_error_neg_deg", "rms_error_deg"]].to_numpy()
    inside = (values[:, :2] >= BAND["lower"]) & (values[:, :2] <= BAND["upper"])
    passed = inside.sum() + (values[:, 2] <= BAND["upper"]).sum()
    assert passed / values.size >= 0.9


def test_multi_level_unit_is_the_levels_in_series(model):
    """O-C2 under a pure moment: the same moment passes through C0-C1 and C1-C2, so the unit's
    rotation is the sum of the two levels' (within 0.5 deg: the joints' small translations and the
    finite-rotation composition differ between the two set-ups)."""
    from spine_model.cases.segment import flexibility_curve
    moments = np.array([-3.0, -1.0, 1.0, 3.0])

    def at(level):
        curve = flexibility_curve(model, level, "flexion_extension", 3.0, 36)
        return np.interp(moments, curve["moment_Nm"], curve["rotation_deg"])

    assert at("C0-C2") == pytest.approx(at("C0-C1") + at("C1-C2"), abs=0.5)
    with pytest.raises(ValueError, match="upper first"):
        flexibility_curve(model, "C2-C0", "flexion_extension")
