#!/usr/bin/env python
"""Diagnose the NBDL head flexion with the neck-muscle controller (docs/diagnosis_nbdl_controller.md).

Usage::

    python scripts/diagnose_nbdl_controller.py results [--results /work/main/results]
    python scripts/diagnose_nbdl_controller.py capacity [--series nbdl15g_frontal ...]

``results``: reads finished NBDL cases (timeseries.csv of ``<results>/cases/nbdl*_mean[_nomuscles]``)
and the volunteers' curves, and prints per case: peak flexion and time against the volunteers,
the head angle at fixed times, the number of saturated muscles, the extensors' engaged share of
their maximum isometric force, the largest force / F_max, the level rotations at the peak.
``capacity``: runs the mean input with bounding excitations instead of the controller (every
extensor fully excited and every flexor released, or flexors at the tonic level; and the tonic
activation held constant; from a chosen onset), which bound what any excitation of these muscles can do on this passive neck; prints
the peak flexion and its time. ``moments``: the isometric sagittal moment of every muscle at full
activation at each level in the upright posture (the tonic solve's linear map). ``rest``: the
muscle-held rest posture of a few controller parameter sets (its two branches). ``arms``: the
extensors' fibre lengths, passive force and full-activation moment (and arms) per level at the
poses of a finished case (``--case``, ``--times-ms``).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from spine_model import REPO


from spine_model.loading import nbdl

TIMES_MS = (50, 75, 100, 125, 150, 175, 200)
LEVELS = ("C0-C1", "C1-C2", "C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7", "C7-T1")


def reference_peak(series: str) -> dict:
    """Volunteers' mean curve peak flexion and its time, and the SD of the per-run peaks."""
    head, _ = nbdl.read_nbdl(REPO / "reference_data" / series)
    mean = nbdl.subject_rows(head, nbdl.MEAN)
    runs = [nbdl.subject_rows(head, s)["y_rot_deg"].max() for s in nbdl.subject_ids(head)]
    k = int(np.argmax(mean["y_rot_deg"].to_numpy()))
    return {"peak_deg": float(mean["y_rot_deg"].iloc[k]), "time_ms": float(mean["time_ms"].iloc[k]),
            "runs_peak_mean_deg": float(np.mean(runs)), "runs_peak_sd_deg": float(np.std(runs, ddof=1)),
            "curve": mean}


def muscle_roles(names: list[str]) -> np.ndarray:
    """+1 extensor / -1 flexor of every muscle, from the tonic solve (its sagittal-role rule)."""
    from spine_model import G_STANDARD
    from spine_model.mbs.musculature import CONTROLLED, Musculature, NeckController
    from spine_model.loading.posture import tonic_activation
    from spine_model.model.parameters import resolve_model

    model = resolve_model()
    m = Musculature(model, CONTROLLED, controller=NeckController(0.0, 0.0, 0.0, 0.0, 0.02))
    role = tonic_activation(model, m, G_STANDARD, 0.02).extensor_sign
    return pd.Series(role, index=m.names).reindex(names).to_numpy()


def case_summary(case_dir: Path, reference: dict, f_max: pd.Series, roles: np.ndarray | None) -> dict:
    ts = pd.read_csv(case_dir / "timeseries.csv")
    t, angle = ts["time_ms"].to_numpy(), ts["head_angle_deg"].to_numpy()
    k = int(np.argmax(angle))
    out = {"case": case_dir.name, "peak_deg": angle[k], "time_peak_ms": t[k],
           "ref_peak_deg": reference["peak_deg"], "ref_time_ms": reference["time_ms"]}
    ref_t, ref_a = reference["curve"]["time_ms"].to_numpy(), reference["curve"]["y_rot_deg"].to_numpy()
    for time in TIMES_MS:
        out[f"angle_{time}ms"] = float(np.interp(time, t, angle))
        out[f"ref_{time}ms"] = float(np.interp(time, ref_t, ref_a))
    out.update({f"rot_{lvl}_at_peak": float(ts[f"rotation_{lvl}_deg"].iloc[k]) for lvl in LEVELS})
    act = ts.filter(regex="^muscle_activation_")
    if act.empty:
        return out
    names = [c[len("muscle_activation_"):] for c in act.columns]
    force = ts[[f"muscle_force_{n}_N" for n in names]].to_numpy()
    fmax = f_max.reindex(names).to_numpy()
    saturated = (act.to_numpy() >= 0.99).sum(axis=1)
    ratio = force / fmax
    ext = roles > 0
    out.update(saturated_at_peak=int(saturated[k]), saturated_max=int(saturated.max()),
               first_saturation_ms=float(t[np.argmax(saturated > 0)]) if saturated.max() > 0 else np.nan,
               extensor_force_share_at_peak=float(force[k, ext].sum() / fmax[ext].sum()),
               extensor_mean_activation_at_peak=float(act.to_numpy()[k, ext].mean()),
               extensor_mean_activation_100ms=float(act.to_numpy()[np.searchsorted(t, 100.0), ext].mean()),
               flexor_mean_activation_at_peak=float(act.to_numpy()[k, ~ext].mean()),
               max_force_ratio=float(ratio.max()), max_force_ratio_muscle=names[int(np.argmax(ratio.max(axis=0)))],
               max_force_ratio_ms=float(t[int(np.argmax(ratio.max(axis=1)))]))
    return out


def results_report(results: Path) -> pd.DataFrame:
    muscles = pd.read_csv(REPO / "spine_model" / "model" / "data" / "muscles.csv", keep_default_na=False)
    f_max = pd.Series(muscles["max_isometric_force_N"].to_numpy(float), index=muscles["name"])
    rows, roles = [], None
    for series in ("nbdl8g_frontal", "nbdl15g_frontal"):
        reference = reference_peak(series)
        print(f"{series}: volunteers' mean curve peak {reference['peak_deg']:.1f} deg at {reference['time_ms']:.1f} ms; "
              f"per-run peaks {reference['runs_peak_mean_deg']:.1f} +/- {reference['runs_peak_sd_deg']:.1f} deg")
        for suffix in ("", "_nomuscles"):
            case_dir = results / "cases" / f"{series}_mean{suffix}"
            if not (case_dir / "timeseries.csv").exists():
                continue
            if roles is None and not suffix:
                names = [c[len("muscle_activation_"):] for c in
                         pd.read_csv(case_dir / "timeseries.csv", nrows=1).filter(regex="^muscle_activation_").columns]
                roles = muscle_roles(names)
            rows.append(case_summary(case_dir, reference, f_max, roles))
    table = pd.DataFrame(rows).set_index("case").T
    print(table.to_string(float_format=lambda v: f"{v:.3g}"))
    return table


class _FixedExcitation:
    """A stand-in controller: a fixed excitation per muscle from ``onset_s`` on (the tonic one
    before), for the capacity bounds; the rest state is the controller's (its static activation)."""

    def __init__(self, controller, onset_s: float, excitation_of):
        self.controller, self.onset_s, self.excitation_of = controller, onset_s, excitation_of

    def __getattr__(self, name):
        return getattr(self.controller, name)

    def excitation(self, musculature, time_s):
        tonic = np.broadcast_to(musculature.rest_activation, (len(musculature.names),))
        return np.asarray(tonic if time_s < self.onset_s else self.excitation_of(musculature, tonic), dtype=float)


def capacity_run(series: str, variant: str, onset_s: float = 0.0, end_time: float = 0.299) -> dict:
    """Peak flexion of the mean input with a bounding excitation (``variant``) from ``onset_s``
    (the tonic excitation before): 'extensors_max' (every extensor u = 1, every flexor u = 0),
    'extensors_max_tonic_flexors' (flexors held at their tonic level) or 'tonic' (u = tonic)."""
    import time

    from spine_model.mbs import musculature as mus
    from spine_model.cases.volunteer import run_nbdl_frontal
    from spine_model.model.parameters import resolve_model
    from spine_model.mbs.simulate import SimulationError, SolverSettings

    _, t1 = nbdl.read_nbdl(REPO / "reference_data" / series)
    motion = nbdl.t1_motion(nbdl.subject_rows(t1, nbdl.MEAN), nbdl.MEAN)
    base = mus.NeckController(0.5, 0.4, 1.0, 0.02, 0.02)
    rules = {"extensors_max": lambda m, tonic: np.where(m.extensor_sign > 0, 1.0, 0.0),
             "extensors_max_tonic_flexors": lambda m, tonic: np.where(m.extensor_sign > 0, 1.0, tonic),
             "tonic": lambda m, tonic: tonic}
    controller = _FixedExcitation(base, onset_s, rules[variant])
    start = time.perf_counter()
    try:
        ts, metrics, info = run_nbdl_frontal(resolve_model(), motion, SolverSettings(end_time=end_time),
                                             controller=controller, case=f"capacity {variant}")
    except SimulationError as error:  # e.g. the muscle-force bound: reported, not hidden
        return {"series": series, "variant": variant, "onset_ms": onset_s * 1e3, "status": f"failed: {error}"}
    values = dict(zip(metrics["metric"], metrics["value"]))
    t = ts["time_ms"].to_numpy()
    angle = ts["head_angle_deg"].to_numpy()
    return {"series": series, "variant": variant, "onset_ms": onset_s * 1e3, "peak_deg": values["peak_head_flexion_deg"],
            "time_peak_ms": values["time_peak_head_flexion_ms"],
            **{f"angle_{x}ms": float(np.interp(x, t, angle)) for x in TIMES_MS},
            "max_force_ratio": info.max_force_ratio, "status": "ok", "wall_s": time.perf_counter() - start}


def moments_report() -> pd.DataFrame:
    """Sagittal (y) level moments [Nm] at full activation, upright, isometric: all extensors, all
    flexors (the controller's roles), the tonic activation, gravity; extension negative."""
    from spine_model import G_STANDARD
    from spine_model.mbs.musculature import CONTROLLED, Musculature, NeckController
    from spine_model.loading.posture import tonic_activation, upright_level_moments
    from spine_model.model.parameters import BODIES, resolve_model

    model = resolve_model()
    m = Musculature(model, CONTROLLED, controller=NeckController(0.5, 0.4, 1.0, 0.02, 0.02))
    tonic = tonic_activation(model, m, G_STANDARD, 0.02)
    _, columns, linear = upright_level_moments(model, m, "T1", list(BODIES))
    my = columns.reshape(len(LEVELS), 3, -1)[:, 1, :]  # (levels, M)
    ext = tonic.extensor_sign > 0
    unit_x = linear(np.vstack([[1.0, 0.0, 0.0], np.zeros((len(linear.above) - 1, 3))]), np.zeros((len(linear.above), 3)))
    table = pd.DataFrame({"extensors_full_Nm": my[:, ext].sum(axis=1), "flexors_full_Nm": my[:, ~ext].sum(axis=1),
                          "tonic_Nm": my @ tonic.activation, "gravity_Nm": G_STANDARD * linear.gravity_unit[:, 1],
                          "arm_of_head_x_force_m": unit_x[:, 1]}, index=LEVELS)
    print(table.to_string(float_format=lambda v: f"{v:.3g}"))
    mixed = [n for n, e, col in zip(m.names, ext, my.T) if (e and (col > 0.2).any()) or (not e and (col < -0.2).any())]
    print("muscles acting against their role at some level (> 0.2 Nm at full activation):", ", ".join(mixed))
    print("tonic activation max", tonic.activation.max(), "at", [m.names[i] for i in np.argsort(-tonic.activation)[:4]])
    return table


#: controller parameter sets (K_p, K_d, K_l, delay [s], co-contraction) whose rest posture is printed
REST_SETS = ((0.5, 0.4, 1.0, 0.02, 0.02), (0.75, 0.6, 1.5, 0.01, 0.035), (1.0, 0.4, 1.0, 0.02, 0.02),
             (0.5, 0.4, 1.0, 0.02, 0.05), (0.6667, 0.5333, 1.333, 0.01, 0.03))


def rest_report() -> pd.DataFrame:
    """The muscle-held rest posture (head pitch, level rotations [deg]) of each of :data:`REST_SETS`."""
    from spine_model import G_STANDARD
    from spine_model.loading.posture import muscle_rest_state
    from spine_model.mbs.musculature import NeckController
    from spine_model.model.parameters import resolve_model

    model = resolve_model()
    rows = []
    for gains in REST_SETS:
        _, _, rest = muscle_rest_state(model, NeckController(*gains), G_STANDARD, "rest posture")
        rows.append({"controller": gains, "head_pitch_deg": rest.head_pitch_deg, **rest.level_rotation_deg})
    table = pd.DataFrame(rows)
    print(table.to_string(float_format=lambda v: f"{v:.2f}"))
    return table


def arms_report(results: Path, case: str, times_ms: list[float], curved: bool = False) -> pd.DataFrame:
    """Muscle mechanics at the poses of a finished case (``<results>/cases/<case>/poses.csv``, planar):
    per time, the extensors' (controller role) normalised fibre length (median, range), their passive
    fibre force (sum, N), and at every level the sagittal moment [Nm] of all extensors at full
    activation, isometric, about the level centre (moving with the lower vertebra), with the
    F_max-weighted mean moment arm [mm] (moment / tension, extension negative) and the number of
    extensors whose arm at the level is zero or flexing (> 1 mm). ``curved``: with the via points of
    :mod:`spine_model.mbs.muscle_via` (the poses stay those of the case)."""
    from spine_model.mbs.musculature import CONTROLLED, Musculature, NeckController
    from spine_model.loading.posture import _LevelMoments, tonic_activation
    from spine_model import G_STANDARD
    from spine_model.model.parameters import BODIES, resolve_model

    model = resolve_model()
    free = list(BODIES)
    from spine_model.mbs.muscle_via import model_curved_paths

    m = Musculature(model, CONTROLLED, controller=NeckController(0.5, 0.4, 1.0, 0.02, 0.02),
                    paths=model_curved_paths(model) if curved else None)
    role = tonic_activation(model, m, G_STANDARD, 0.02).extensor_sign
    cg0 = {b: np.asarray(model.body(b)["cg"], dtype=float) for b in free}
    m.bind(free, cg0)
    linear = _LevelMoments(model, free, "T1")
    order = linear.above + ["T1"]
    poses = pd.read_csv(results / "cases" / case / "poses.csv")
    params = m._array_parameters
    rows = []
    for time in times_ms:
        at = poses[np.isclose(poses["time_ms"], time)]
        if at.empty:
            raise SystemExit(f"{case}: no pose at {time} ms")
        pos, rot = {}, {}
        for b in free:
            r = at[at["body"] == b].iloc[0]
            a = np.radians(r["sagittal_angle_deg"])
            pos[b] = np.array([r["x_m"], r["y_m"], r["z_m"]])
            rot[b] = np.array([[np.cos(a), 0.0, np.sin(a)], [0.0, 1.0, 0.0], [-np.sin(a), 0.0, np.cos(a)]])
        zero = m.body_loads(pos, rot, activation=np.zeros(len(m.names)))
        l_norm = np.sqrt((zero["length"] - params.tendon_slack_length) ** 2 + params.fibre_thickness_squared) \
            / params.optimal_fibre_length
        ext = role > 0
        row = {"time_ms": time, "head_pitch_deg": float(at[at["body"] == "C0"]["sagittal_angle_deg"].iloc[0]),
               "ext_lnorm_median": float(np.median(l_norm[ext])), "ext_lnorm_max": float(l_norm[ext].max()),
               "ext_passive_force_N": float(zero["tension"][ext].sum()),
               "ext_passive_over_fmax": float(zero["tension"][ext].sum() / params.max_isometric_force[ext].sum())}
        # level centres moved with the lower body of each level
        centres = np.array([pos[lo] + rot[lo] @ (linear.centres[k] - cg0[lo]) for k, lo in enumerate(order[1:])])
        moment = np.zeros(len(order) - 1)
        arm_num, active_sum, wrong = np.zeros(len(order) - 1), 0.0, np.zeros(len(order) - 1, dtype=int)
        for i in np.nonzero(ext)[0]:
            unit = np.zeros(len(m.names))
            unit[i] = 1.0
            full = m.body_loads(pos, rot, activation=unit)
            tension = full["tension"][i] - zero["tension"][i]
            active_sum += tension
            f = np.array([full["force"][b] - zero["force"][b] for b in linear.above])
            tq = np.array([full["torque"][b] - zero["torque"][b] for b in linear.above])
            arms = np.array([pos[b] for b in linear.above])[None, :, :] - centres[:, None, :]
            my = (np.einsum("kj,kji->ki", linear.mask, np.cross(arms, f[None]) + tq[None]))[:, 1]
            moment += my
            if tension > 0:
                crossed = np.abs(my) > 1e-9
                wrong += (crossed & (my / tension > -1e-3)).astype(int)
        levels = [f"{u}-{l}" for u, l in zip(order[:-1], order[1:])]
        for k, lvl in enumerate(levels):
            row[f"M_ext_{lvl}_Nm"] = float(moment[k])
            row[f"n_ext_not_extending_{lvl}"] = int(wrong[k])
        row["ext_active_tension_N"] = float(active_sum)
        rows.append(row)
    table = pd.DataFrame(rows).set_index("time_ms").T
    print(table.to_string(float_format=lambda v: f"{v:.3g}"))
    return table


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("what", choices=["results", "capacity", "moments", "rest", "arms"])
    ap.add_argument("--case", default="nbdl15g_frontal_mean")
    ap.add_argument("--curved", action="store_true", help="arms: with the curved-path via points")
    ap.add_argument("--times-ms", nargs="+", type=float, default=[0.0, 100.0, 166.0, 193.5])
    ap.add_argument("--results", type=Path, default=Path("/work/main/results"))
    ap.add_argument("--series", nargs="+", default=["nbdl15g_frontal"])
    ap.add_argument("--variants", nargs="+", default=["extensors_max"])
    ap.add_argument("--onsets-ms", nargs="+", type=float, default=[0.0])
    args = ap.parse_args(argv)
    if args.what == "results":
        results_report(args.results)
        return 0
    if args.what == "moments":
        moments_report()
        return 0
    if args.what == "arms":
        arms_report(args.results, args.case, args.times_ms, curved=args.curved)
        return 0
    if args.what == "rest":
        rest_report()
        return 0
    for series in args.series:
        for variant in args.variants:
            for onset in args.onsets_ms:
                print(capacity_run(series, variant, onset * 1e-3), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
