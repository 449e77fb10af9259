"""The model file of a case (model.yaml): the resolved model and its declaration round-trip exactly,
a case runs from the written file with the same result, and a damaged file fails with its name."""
import numpy as np
import pytest

from spine_model.cases.whiplash import run_whiplash
from spine_model.loading.pulses import triangular_pulse
from spine_model.mbs.builder import BuildOptions, build
from spine_model.mbs.simulate import SolverSettings, run_dynamic, timeseries
from spine_model.model.definition import ModelChoices, define, read_model_file, write_model_file
from spine_model.model.parameters import BODIES, ModelParameterError, resolve_model

SHORT = SolverSettings(end_time=0.06, step_size=1e-4, output_period=1e-3)
"""60 ms of the 8.5 g pulse: the S-shape, with every element type loaded."""


@pytest.fixture(scope="module")
def overridden():
    # an override, so the file must carry it (and its marked source) back
    return resolve_model({"ligament.damping_time": 0.004})


def test_resolved_model_and_definition_round_trip(overridden, tmp_path):
    definition = define(overridden, ModelChoices())
    path = tmp_path / "model.yaml"
    write_model_file(path, overridden, definition)
    model, read = read_model_file(path)
    assert model.overrides == overridden.overrides
    assert model.parameters == overridden.parameters  # value, unit, range and source of every parameter
    for table in ("bodies", "landmarks", "joints", "articulation_nodes", "bony_contacts"):
        assert getattr(model, table).equals(getattr(overridden, table)), table
    # the declaration read back equals the one declared from the read model (YAML keeps floats exactly)
    again = define(model, ModelChoices())
    assert read.to_dict() == again.to_dict() == definition.to_dict()
    assert [b.name for b in read.bodies] == list(BODIES)
    assert len(read.ligaments) == 6 * 7 and len(read.facets) == 12 and len(read.articulations) == 2


@pytest.mark.filterwarnings("ignore:.*IMPLAUSIBLE PULSE")  # 60 ms of a 105 ms pulse, on purpose
def test_a_case_runs_from_its_written_model_file(overridden, tmp_path):
    """The 8.5 g whiplash case (first 60 ms) from the resolved model, from the model read back from
    model.yaml, and built straight from the declaration in the file: the same motion (same process,
    same arithmetic: agreement to 1e-9 deg, mm and N m, far below any physical tolerance)."""
    pulse = triangular_pulse(8.5, 105.0)
    series, _, info = run_whiplash(overridden, pulse, SHORT, case="direct")
    path = tmp_path / "model.yaml"
    write_model_file(path, overridden, info.definition)
    model, definition = read_model_file(path)
    from_file, _, _ = run_whiplash(model, pulse, SHORT, case="from model.yaml")
    built = build(definition, BuildOptions(bodies=list(BODIES), fixed_body="T1", base_acceleration=pulse))
    from_definition = timeseries(built, run_dynamic(built, SHORT, context="from the definition"), base_acceleration=pulse)
    assert np.abs(series["head_x_mm"]).max() > 10.0  # the head moved
    for other in (from_file, from_definition):
        for column in ("head_x_mm", "head_z_mm", "head_rotation_deg", "rotation_C4-C5_deg", "section_moment_y_C4-C5_Nm"):
            assert np.allclose(other[column], series[column], rtol=0, atol=1e-9), column


def test_definition_and_build_options_must_agree(overridden):
    definition = define(overridden, ModelChoices(bodies=("C3", "C4"), ligaments=False))
    with pytest.raises(ModelParameterError, match="not those of the model definition"):
        build(definition, BuildOptions())


def test_damaged_model_file_names_the_file(overridden, tmp_path):
    path = tmp_path / "model.yaml"
    write_model_file(path, overridden, define(overridden))
    text = path.read_text()
    (tmp_path / "cut.yaml").write_text(text.replace("parameters:", "parameterz:", 1))
    with pytest.raises(ModelParameterError, match="cut.yaml: not a resolved model"):
        read_model_file(tmp_path / "cut.yaml")
    (tmp_path / "list.yaml").write_text("- 1\n- 2\n")
    with pytest.raises(ModelParameterError, match="list.yaml: expected a mapping"):
        read_model_file(tmp_path / "list.yaml")
