"""Curved neck-muscle paths (spine_model.mbs.muscle_via): via points on the vertebrae a muscle passes."""
import numpy as np
import pandas as pd
import pytest

from spine_model.laws.muscle_paths import path_length
from spine_model.mbs.muscle_via import CHAIN, VIA_KIND, curved_paths, model_curved_paths
from spine_model.mbs.musculature import load_muscle_tables, muscle_path_points
from spine_model.model.parameters import resolve_model


@pytest.fixture(scope="module")
def tables():
    model = resolve_model()
    _, straight = load_muscle_tables()
    return model, straight, model_curved_paths(model, straight)


def test_rest_lengths_are_unchanged(tables):
    """The via points lie on the rest path: every muscle's rest length is the straight one within
    1 micrometre (round-off of the interpolated points only)."""
    _, straight, curved = tables
    for name in straight["muscle"].unique():
        assert path_length(muscle_path_points(curved, name)) == pytest.approx(
            path_length(muscle_path_points(straight, name)), abs=1e-6), name


def test_via_points_sit_on_passed_vertebrae_at_their_cg_height(tables):
    model, straight, curved = tables
    via = curved[curved["kind"] == VIA_KIND]
    assert len(via) > 0
    for row in via.itertuples():
        own = straight[straight["muscle"] == row.muscle]["body"].tolist()
        levels = [CHAIN.index(b) for b in own]
        assert row.body not in own
        assert min(levels) < CHAIN.index(row.body) < max(levels), (row.muscle, row.body)
        assert row.z_m == pytest.approx(float(model.body(row.body)["cg"][2]), abs=1e-9)
    # every via point sits on a segment whose (non-via) end bodies bracket its vertebra
    for name, rows in curved.groupby("muscle"):
        rows = rows.sort_values("point_index")
        fixed = [CHAIN.index(b) for b, k in zip(rows["body"], rows["kind"]) if k != VIA_KIND]
        position = 0
        for body, kind in zip(rows["body"], rows["kind"]):
            if kind != VIA_KIND:
                position += 1
                continue
            lo, hi = sorted(fixed[position - 1:position + 1])
            assert lo < CHAIN.index(body) < hi, (name, body)
    # point indices run 0..n-1 per muscle, origin and insertion kept
    for name, rows in curved.groupby("muscle"):
        assert rows["point_index"].tolist() == list(range(len(rows)))
        s = straight[straight["muscle"] == name].sort_values("point_index")
        np.testing.assert_allclose(rows.sort_values("point_index")[["x_m", "y_m", "z_m"]].to_numpy()[[0, -1]],
                                   s[["x_m", "y_m", "z_m"]].to_numpy()[[0, -1]], atol=0.0)


def test_a_head_to_t1_line_gets_one_via_point_per_cervical_vertebra():
    paths = pd.DataFrame({"muscle": ["m", "m"], "point_index": [0, 1], "body": ["C0", "T1"],
                          "x_m": [-0.05, -0.06], "y_m": [0.01, 0.01], "z_m": [0.20, -0.01],
                          "osim_body": ["skull", "thorax"], "osim_point_name": ["a", "b"], "kind": ["fixed", "fixed"],
                          "source": ["s", "s"]})
    cg_z = {b: 0.18 - 0.02 * k for k, b in enumerate(CHAIN)}
    out = curved_paths(paths, cg_z)
    assert out["body"].tolist() == list(CHAIN)
    assert out["z_m"].is_monotonic_decreasing
    with pytest.raises(ValueError, match="no CG height"):
        curved_paths(paths, {"C0": 0.2})
