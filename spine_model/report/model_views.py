"""Figures drawn from the built model's own geometry: Fig 03 (model views), Fig 08 (postures)."""
from __future__ import annotations

import numpy as np
import pandas as pd
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from spine_model.model.definition import disc_frame  # noqa: E402
from spine_model.model.parameters import BODIES, DISC_LEVELS, ResolvedModel  # noqa: E402

OUTLINE = ["body_anterior_superior", "body_anterior_inferior", "body_posterior_inferior", "body_posterior_superior"]
POSTERIOR = ["body_posterior_superior", "lamina_superior", "spinous_superior", "spinous_tip", "spinous_inferior",
             "lamina_inferior", "body_posterior_inferior"]
LIGAMENT_COLOURS = {"ALL": "tab:red", "PLL": "tab:orange", "LF": "tab:green", "ISL": "tab:purple",
                    "SSL": "tab:brown", "JC": "tab:pink"}


def _points(model: ResolvedModel, body: str, names: list[str]) -> np.ndarray | None:
    rows = model.landmarks[model.landmarks["body"] == body].set_index("landmark")
    if not all(n in rows.index for n in names):
        return None
    return rows.loc[names, ["x_m", "y_m", "z_m"]].to_numpy(float)


def body_outlines(model: ResolvedModel, bodies=BODIES) -> dict[str, list[np.ndarray]]:
    """Polylines (global, m) of each body: vertebral body quadrilateral, posterior arch; head points."""
    outlines = {}
    for body in bodies:
        lines = []
        for names, closed in ((OUTLINE, True), (POSTERIOR, False)):
            points = _points(model, body, names)
            if points is not None:
                lines.append(np.vstack([points, points[:1]]) if closed else points)
        if body == "C0":  # head: circle of its sagittal radius of gyration around the CG (from the inertia)
            data = model.body(body)
            radius = float(np.sqrt(data["inertia"][1, 1] / data["mass"]))
            angle = np.linspace(0.0, 2.0 * np.pi, 73)
            lines.append(np.column_stack([data["cg"][0] + radius * np.cos(angle), np.zeros_like(angle),
                                          data["cg"][2] + radius * np.sin(angle)]))
        if len(lines) <= (1 if body == "C0" else 0):  # C0, C1: landmarks as a closed polygon around the CG
            rows = model.landmarks[model.landmarks["body"] == body]
            points = rows[["x_m", "y_m", "z_m"]].to_numpy(float)
            cg = model.body(body)["cg"]
            order = np.argsort(np.arctan2(points[:, 2] - cg[2], points[:, 0] - cg[0]))
            points = points[order]
            lines.append(np.vstack([points, points[:1]]))
        outlines[body] = lines
    return outlines


def plot_model_views(model: ResolvedModel):
    """Fig 03: sagittal and oblique views with bodies, CGs, discs and ligaments."""
    from spine_model.model.definition import ligament_definitions
    figure = plt.figure(figsize=(11, 6))
    sagittal = figure.add_subplot(1, 2, 1)
    oblique = figure.add_subplot(1, 2, 2, projection="3d")
    outlines = body_outlines(model)
    ligaments = ligament_definitions(model, DISC_LEVELS)
    for body, lines in outlines.items():
        for line in lines:
            sagittal.plot(line[:, 0] * 1e3, line[:, 2] * 1e3, color="0.3", lw=1)
            oblique.plot(line[:, 0] * 1e3, line[:, 1] * 1e3, line[:, 2] * 1e3, color="0.3", lw=1)
        cg = model.body(body)["cg"] * 1e3
        sagittal.plot(cg[0], cg[2], "k+", ms=6)
        sagittal.annotate(body, (cg[0], cg[2]), xytext=(6, 0), textcoords="offset points", fontsize=8)
    for level in DISC_LEVELS:
        upper, lower = level.split("-")
        centre, frame = disc_frame(model, upper, lower)
        c = centre * 1e3
        sagittal.plot(c[0], c[2], "s", color="tab:blue", ms=5, label="disc bushing" if level == DISC_LEVELS[0] else None)
        oblique.scatter(c[0], c[1], c[2], color="tab:blue", marker="s", s=12)
    for level in ("C0-C1", "C1-C2"):
        c = model.joint_centre(level) * 1e3
        sagittal.plot(c[0], c[2], "D", color="tab:cyan", ms=5, label="articulation" if level == "C0-C1" else None)
        oblique.scatter(c[0], c[1], c[2], color="tab:cyan", marker="D", s=12)
    from spine_model.model.definition import facet_definitions
    for facet in facet_definitions(model, DISC_LEVELS):
        c, n = facet.point * 1e3, facet.frame[:, 2] * 4.0
        label = "facet contact (normal)" if (facet.level, facet.side) == (DISC_LEVELS[0], "left") else None
        sagittal.annotate("", xy=(c[0] + n[0], c[2] + n[2]), xytext=(c[0], c[2]),
                          arrowprops={"arrowstyle": "->", "color": "tab:olive"})
        sagittal.plot(c[0], c[2], "o", color="tab:olive", ms=3, label=label)
        oblique.scatter(c[0], c[1], c[2], color="tab:olive", s=8)
    seen = set()
    for ligament in ligaments:
        a, b = ligament.upper_point * 1e3, ligament.lower_point * 1e3
        colour = LIGAMENT_COLOURS[ligament.law_type]
        label = ligament.law_type if ligament.law_type not in seen else None
        seen.add(ligament.law_type)
        sagittal.plot([a[0], b[0]], [a[2], b[2]], color=colour, lw=1.5, label=label)
        oblique.plot([a[0], b[0]], [a[1], b[1]], [a[2], b[2]], color=colour, lw=1.2)
    sagittal.set_aspect("equal")
    sagittal.set_xlabel("x anterior [mm]")
    sagittal.set_ylabel("z superior [mm]")
    sagittal.set_title("sagittal view (from the left)")
    sagittal.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    oblique.set_xlabel("x [mm]")
    oblique.set_ylabel("y left [mm]")
    oblique.set_zlabel("z [mm]")
    oblique.view_init(elev=15, azim=-130)
    oblique.set_title("oblique rear view")
    figure.suptitle("Model built from the HYOID-derived geometry (origin: T1 superior end-plate centre)")
    figure.tight_layout()
    return figure


def plot_postures(model: ResolvedModel, poses: pd.DataFrame, times_ms=(0.0, 60.0, 120.0), title: str = "",
                  bodies=None, height: float = 5.0, seat: pd.DataFrame | None = None):
    """Fig 08: sagittal posture at the given times from the simulated body poses (``bodies``:
    default the cervical BODIES; the whole-spine rear impact passes WHOLE_SPINE_BODIES). ``seat``:
    outline lines (columns part, index, x_m, z_m and optionally time_ms; spine_model.cases.seat.seat_geometry_table)
    drawn in every panel (at the panel's time when the table has time_ms)."""
    outlines = body_outlines(model, BODIES if bodies is None else bodies)
    figure, axes = plt.subplots(1, len(times_ms), figsize=(4 * len(times_ms), height), sharey=True)
    available = np.unique(poses["time_ms"])
    for axis, wanted in zip(np.atleast_1d(axes), times_ms):
        time = available[np.argmin(np.abs(available - wanted))]
        frame = poses[poses["time_ms"] == time].set_index("body")
        for body, lines in outlines.items():
            cg0 = model.body(body)["cg"]
            pose = frame.loc[body]
            angle = np.radians(pose["sagittal_angle_deg"])
            rotation = np.array([[np.cos(angle), np.sin(angle)], [-np.sin(angle), np.cos(angle)]])  # about +y
            position = np.array([pose["x_m"], pose["z_m"]])
            for line in lines:
                local = line[:, [0, 2]] - cg0[[0, 2]]
                moved = position + local @ rotation.T
                axis.plot(moved[:, 0] * 1e3, moved[:, 1] * 1e3, color="0.2", lw=1)
            axis.plot(position[0] * 1e3, position[1] * 1e3, "k+", ms=5)
        if seat is not None:
            outline = seat
            if "time_ms" in seat.columns:  # the seat outline per output time (the seat back turns)
                times = np.unique(seat["time_ms"])
                outline = seat[seat["time_ms"] == times[np.argmin(np.abs(times - time))]]
            for part, line in outline.groupby("part"):
                line = line.sort_values("index")
                axis.plot(line["x_m"] * 1e3, line["z_m"] * 1e3, color="tab:blue", lw=3, alpha=0.6)
        axis.set_aspect("equal")
        axis.set_title(f"{time:.0f} ms")
        axis.set_xlabel("x anterior [mm]")
        axis.grid(alpha=0.3)
    np.atleast_1d(axes)[0].set_ylabel("z superior [mm]")
    figure.suptitle(title or "Model posture (T1 frame)")
    figure.tight_layout()
    return figure
