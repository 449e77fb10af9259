"""Model tables: every value has unit and source; overrides by name; bad names and values rejected."""
import math

import pandas as pd
import pytest
import yaml

from spine_model.model.definition import write_model_file

from spine_model.model.parameters import (LIGAMENT_TYPES, DISC_LEVELS, DATA_DIR, ModelParameterError,
                                          read_parameter_table, resolve_model)


def test_every_parameter_has_unit_source_and_range(model):
    for name, parameter in model.parameters.items():
        assert parameter.unit and parameter.source, name
        assert parameter.min <= parameter.value <= parameter.max, name
        assert math.isfinite(parameter.value)


def test_model_is_complete(model):
    for level in DISC_LEVELS:
        for name in ["k_flexion", "k_lateral_bending", "k_axial_rotation"]:
            assert f"disc.{level}.{name}" in model.parameters
        assert f"ligament.{level}.stiffness_scale" in model.parameters
    for kind in LIGAMENT_TYPES:
        for name in ["stiffness", "toe_elongation", "failure_elongation"]:
            assert f"ligament.{kind}.{name}" in model.parameters


def test_ligament_parameters_match_their_reference_fit(model):
    from spine_model.cases.config import REPO
    fits = pd.read_csv(REPO / "reference_data/mattucci2015_ligaments/ligament_laws.csv").set_index("ligament")
    for kind in LIGAMENT_TYPES:
        row = fits.loc["CL" if kind == "JC" else kind]
        assert model.value(f"ligament.{kind}.stiffness") == pytest.approx(row.stiffness_N_per_mm * 1e3, rel=1e-4)
        assert model.value(f"ligament.{kind}.toe_elongation") == pytest.approx(row.toe_elongation_mm * 1e-3, rel=1e-4)
        assert model.value(f"ligament.{kind}.failure_elongation") == pytest.approx(row.failure_elongation_mm * 1e-3, rel=1e-4)


def test_override_applies_and_is_recorded(tmp_path):
    resolved = resolve_model({"ligament.damping_time": 0.01})
    assert resolved.value("ligament.damping_time") == 0.01
    path = tmp_path / "model.yaml"
    write_model_file(path, resolved)
    written = yaml.safe_load(path.read_text())
    assert written["overrides"] == {"ligament.damping_time": 0.01}
    assert "[overridden]" in written["parameters"]["ligament.damping_time"]["source"]
    assert len(written["parameters"]) == len(resolved.parameters)


def test_unknown_override_is_rejected_with_suggestion():
    with pytest.raises(ModelParameterError, match="unknown model parameter 'ligament.damping_tim'.*did you mean"):
        resolve_model({"ligament.damping_tim": 0.01})


@pytest.mark.parametrize("value", [-1.0, 1e12, float("nan"), "stiff"])
def test_out_of_range_override_is_rejected(value):
    with pytest.raises(ModelParameterError, match="disc.k_axial"):
        resolve_model({"disc.k_axial": value})


def test_bad_parameter_table_names_file_and_row(tmp_path):
    table = (DATA_DIR / "parameters.csv").read_text().splitlines()
    header = [line for line in table if line.startswith("name,")][0]
    bad = tmp_path / "parameters.csv"
    bad.write_text(header + "\nx.y,1,N/m,0,10,\n")
    with pytest.raises(ModelParameterError, match=r"parameters.csv, data row 1 \('x.y'\): every parameter needs a source"):
        read_parameter_table(bad)
    bad.write_text(header + "\nx.y,20,N/m,0,10,somewhere\n")
    with pytest.raises(ModelParameterError, match="outside its allowed range"):
        read_parameter_table(bad)
    bad.write_text("name,value\nx,1\n")
    with pytest.raises(ModelParameterError, match="missing columns"):
        read_parameter_table(bad)


def test_body_lookup_matches_the_table_and_rejects_unknown_or_duplicate_names(model):
    """ResolvedModel.body (looked up from a per-name cache) returns the bodies.csv row: mass [kg],
    CG [m], symmetric inertia [kg m^2]; a returned CG is a copy (changing it leaves the model
    alone); an unknown or duplicated body name raises naming bodies.csv."""
    import dataclasses
    import numpy as np

    row = model.bodies[model.bodies["body"] == "C3"].iloc[0]
    c3 = model.body("C3")
    assert c3["mass"] == pytest.approx(float(row.mass_kg), rel=1e-12)
    assert np.allclose(c3["cg"], [row.cg_x_m, row.cg_y_m, row.cg_z_m], rtol=0.0, atol=1e-12)
    assert np.allclose(c3["inertia"], c3["inertia"].T) and c3["inertia"][0, 0] == pytest.approx(float(row.Ixx_kgm2))
    c3["cg"][0] += 1.0
    assert model.body("C3")["cg"][0] == pytest.approx(float(row.cg_x_m), abs=1e-12)
    with pytest.raises(ModelParameterError, match="bodies.csv.*C9"):
        model.body("C9")
    duplicated = dataclasses.replace(model, bodies=pd.concat([model.bodies, model.bodies.iloc[[0]]]))
    with pytest.raises(ModelParameterError, match="bodies.csv"):
        duplicated.body(model.bodies.iloc[0]["body"])
