"""Diagnosis of the 8.5 g internal forces (issue 11, second half); see diagnosis_internal_forces.md.

Not part of the pipeline: a reproducible record of how the numbers of the note were measured.

    python docs/diagnosis_internal_forces.py whiplash '{}'            # decomposition + section resultants
    python docs/diagnosis_internal_forces.py whiplash '{"facet.stiffness": 5e5}'
    python docs/diagnosis_internal_forces.py moroney '{}' C3-C4        # posterior elements removed
    python docs/diagnosis_internal_forces.py calibration '{"facet.stiffness": 5e5}'

The whiplash case is spine_model.cases.whiplash.run_whiplash's set-up (T1 fixed, d'Alembert base loads,
triangular 8.5 g / 105 ms pulse, no gravity, no muscles, SolverSettings() = config/config.yaml:
h = 0.1 ms, 300 ms), plus Exudyn sensors on every ligament, facet and bony contact.
"""
import json
import sys

import numpy as np
import pandas as pd
import exudyn as exu
from exudyn.itemInterface import SensorObject

from spine_model.mbs.builder import BuildOptions, build
from spine_model.model.definition import disc_frame
from spine_model.calibration.cervical import NIGHTINGALE, REFERENCE, calibration_check, nightingale_check
from spine_model.cases.segment import BODIES, DIRECTION_AXIS
from spine_model.cases.config import REPO, load_config
from spine_model.model.parameters import DISC_LEVELS, resolve_model
from spine_model.loading.pulses import triangular_pulse
from spine_model.mbs.simulate import (SolverSettings, point_trajectory, relative_rotations, run_dynamic, run_static,
                                      timeseries)
from spine_model.validation.rows import calibration_rows

OV = exu.OutputVariableType


def whiplash(overrides: dict, detail_levels=("C2-C3", "C6-C7")) -> None:
    model = resolve_model(overrides)
    pulse = triangular_pulse(8.5, 105.0)
    built = build(model, BuildOptions(bodies=list(BODIES), fixed_body="T1", base_acceleration=pulse))
    mbs = built.mbs

    def sensor(index, kind):
        return mbs.AddSensor(SensorObject(objectNumber=index, storeInternal=True, outputVariableType=kind))

    # SpringDamper "Force" is the global force VECTOR (not the scalar): its norm is the tension
    ligament_sensors = [(lig, sensor(lig.object_index, OV.Force)) for lig in built.ligaments]
    contact_sensors = [(c, "facets", sensor(c.object_index, OV.ForceLocal)) for c in built.facets] + \
                      [(c, "bony", sensor(c.object_index, OV.ForceLocal)) for c in built.bony_contacts]
    torque_sensors = {lv: sensor(i, OV.TorqueLocal) for lv, i in built.connectors.items()}
    gap_sensors = {lv: (sensor(i, OV.DisplacementLocal), sensor(i, OV.VelocityLocal)) for lv, i in built.connectors.items()}
    run = run_dynamic(built, SolverSettings(), context="diagnosis",
                      acceleration_bodies=tuple(b for b in BODIES if b != "T1"))
    series = timeseries(built, run, base_acceleration=pulse)
    pos, rot, t = run["positions"], run["rotations"], run["time_s"]
    data = mbs.GetSensorStoredData
    print("overrides", overrides)
    print(f"head: drop {series['head_z_mm'].min():.1f} mm, peak extension {series['head_rotation_deg'].min():.1f} deg; "
          f"C0-C1 articulation max tension {series['articulation_axial_C0-C1_N'].max():.0f} N")
    k_axial, tau = model.value("disc.k_axial"), model.value("disc.damping_time")
    print(f"{'level':<7}{'disc T':>8}{'t':>7}{'elastic':>8}{'viscous':>8}{'disc C':>7}{'sect T':>7}{'sect C':>7}"
          f"{'ext M':>7}{'t':>7}   moment share at that time [N m]: disc / ALL / other ligaments / facets / bony"
          f"  | at peak disc T: M, facets, bony [N m]; disc = its torque + the moment of its force at the upper marker")
    details = []
    for level in DISC_LEVELS:
        upper, lower = level.split("-")
        centre0, frame0 = disc_frame(model, upper, lower)
        centre = point_trajectory(pos, rot, built, lower, centre0)
        joint = np.einsum("nij,jk->nik", rot[lower], frame0)   # disc frame, fixed in the lower vertebra
        axis_z = joint[:, :, 2]

        def moment(point, force):  # sagittal moment about the disc centre on the upper body (+ = flexion)
            return np.cross(point - centre, force)[:, 1]

        disc_force = run["connector_forces"][level][:, :3]
        # the bushing's force acts on the upper body at its own marker, the disc-centre point of the
        # upper vertebra (it separates from the lower one by the disc's shear / axial deflection)
        disc_point = point_trajectory(pos, rot, built, upper, centre0)
        disc_on_upper = -np.einsum("nij,nj->ni", joint, disc_force)
        parts = {"disc": (disc_on_upper, moment(disc_point, disc_on_upper)
                          - np.einsum("nij,nj->ni", joint, data(torque_sensors[level])[:, 1:4])[:, 1])}
        elements = [("disc", parts["disc"][0], parts["disc"][1], disc_point)]  # (name, force, moment, point) over time
        for lig, s in ligament_sensors:
            if lig.level != level:
                continue
            top = point_trajectory(pos, rot, built, upper, lig.upper_point)
            bottom = point_trajectory(pos, rot, built, lower, lig.lower_point)
            unit = (top - bottom) / np.linalg.norm(top - bottom, axis=1)[:, None]
            force = -np.linalg.norm(data(s)[:, 1:4], axis=1)[:, None] * unit
            key = "ALL" if lig.kind == "ALL" else "other ligaments"
            f0, m0 = parts.get(key, (0.0, 0.0))
            parts[key] = (f0 + force, m0 + moment(top, force))
            elements.append((f"ligament {lig.kind}", force, moment(top, force), top))
        for contact, key, s in contact_sensors:
            if contact.level != level:
                continue
            force = -np.einsum("nij,nj->ni", np.einsum("nij,jk->nik", rot[lower], contact.frame), data(s)[:, 1:4])
            point = point_trajectory(pos, rot, built, upper, contact.point)
            f0, m0 = parts.get(key, (0.0, 0.0))
            parts[key] = (f0 + force, m0 + moment(point, force))
            elements.append((f"{key} {contact.side}", force, moment(point, force), point))
        section_force = sum(p[0] for p in parts.values())
        section_moment = sum(p[1] for p in parts.values())
        section_axial = -np.einsum("ni,ni->n", section_force, axis_z)  # tension +
        disc_axial = disc_force[:, 2]
        n_t = int(np.argmax(disc_axial))
        n_m = int(np.argmax(section_moment))
        # consistency: the element sum must equal the inertia of the bodies above, m (a + a_T1) about the centre
        above = BODIES[:BODIES.index(upper) + 1]
        inertial = np.zeros(len(t))
        for b in above:
            m = model.body(b)["mass"]
            a = run["accelerations"][b][0] + np.array([pulse(x) for x in t])
            inertial += np.cross(pos[b] - centre, m * a)[:, 1]
            inertia = np.einsum("nij,jk,nlk->nil", rot[b], np.asarray(model.body(b)["inertia"]), rot[b])
            inertial += np.einsum("nij,nj->ni", inertia, run["accelerations"][b][1])[:, 1]
        dz, vz = data(gap_sensors[level][0])[n_t, 3], data(gap_sensors[level][1])[n_t, 3]
        share = " / ".join(f"{parts[k][1][n_m]:.1f}" if k in parts else "0.0"
                           for k in ("disc", "ALL", "other ligaments", "facets", "bony"))
        at_t = ", ".join(f"{parts[k][1][n_t]:.1f}" if k in parts else "0.0" for k in ("facets", "bony"))
        print(f"{level:<7}{disc_axial[n_t]:8.0f}{t[n_t] * 1e3:7.1f}{k_axial * dz:8.0f}{tau * k_axial * vz:8.0f}"
              f"{-disc_axial.min():7.0f}{section_axial.max():7.0f}{-section_axial.min():7.0f}"
              f"{section_moment[n_m]:7.1f}{t[n_m] * 1e3:7.1f}   {share}  | {section_moment[n_t]:.1f}, {at_t}"
              f"   (inertia check at peak M: {inertial[n_m]:.1f} N m; RMS element - inertia over 0-300 ms "
              f"{np.sqrt(np.mean((section_moment - inertial) ** 2)):.1f} N m)")
        details.append((level, t[n_t], n_t, elements, centre, joint, section_force, section_moment, inertial))
    for level, time, n, elements, centre, joint, section_force, section_moment, inertial in details:
        if level not in detail_levels:
            continue
        ax, az = joint[n, :, 0], joint[n, :, 2]
        print(f"\n{level} at its peak disc tension, t = {time * 1e3:.1f} ms: load on the upper body "
              f"(axial: + pushes it up = compression of the cut; shear: + anterior; M: + flexion about the disc centre)")
        for name, force, moment_, point in elements:
            offset = (point[n] - centre[n]) * 1e3
            print(f"  {name:<20} axial {force[n] @ az:7.0f} N  shear {force[n] @ ax:6.0f} N  M {moment_[n]:7.2f} N m  "
                  f"at {offset @ ax:6.1f} mm anterior, {offset @ az:6.1f} mm up")
        print(f"  {'sum':<20} axial {section_force[n] @ az:7.0f} N  shear {section_force[n] @ ax:6.0f} N  "
              f"M {section_moment[n]:7.2f} N m   (inertia of the bodies above: M {inertial[n]:.2f} N m)")


def moroney(overrides: dict, level: str, moment_Nm: float = 1.8) -> None:
    """Pure moments on one segment, intact vs without the posterior elements (facets, bony contact,
    LF, ISL, SSL, JC): Moroney 1988 (abstract) reports stiffness cut by up to 50 %."""
    model = resolve_model(overrides)
    upper, lower = level.split("-")
    print("overrides", overrides, level, f"+-{moment_Nm} N m")
    for direction in ("flexion_extension", "lateral_bending", "axial_rotation"):
        axis, panjabi_sign = DIRECTION_AXIS[direction]
        for sign in (+1, -1):
            angles = []
            for removed in (False, True):
                vector = np.zeros(3)
                vector[axis] = sign * panjabi_sign * moment_Nm
                built = build(model, BuildOptions(bodies=[upper, lower], fixed_body=lower,
                                                  body_torques={upper: (lambda f, v=vector: f * v)}))
                if removed:
                    for lig in built.ligaments:
                        if lig.kind not in ("ALL", "PLL"):
                            built.mbs.SetObjectParameter(lig.object_index, "activeConnector", False)
                    for contact in built.facets + built.bony_contacts:
                        built.mbs.SetObjectParameter(contact.object_index, "activeConnector", False)
                try:
                    result = run_static(built, 20, context=f"{level} {direction} posterior removed={removed}")
                except Exception as error:  # the static solve fails without posterior elements at some levels
                    print(f"  {level} {direction} posterior removed={removed}: no static solution ({str(error)[:80]})")
                    angles.append(float("nan"))
                    continue
                angles.append(float(panjabi_sign * np.degrees(relative_rotations(result["rotations"], upper, lower)[-1, axis])))
            print(f"{direction:<18} {'+' if sign > 0 else '-'}{moment_Nm} N m: intact {angles[0]:7.2f} deg, "
                  f"posterior elements removed {angles[1]:7.2f} deg, stiffness removed / intact {angles[0] / angles[1]:.3f}")


def calibration(overrides: dict) -> None:
    model = resolve_model(overrides)
    tolerances = load_config(REPO / "config" / "config.yaml")["tolerances"]
    _, night = nightingale_check(model, REPO / NIGHTINGALE, load_steps=12)
    night["within_1sd"] = night.lower_rotation_deg.le(night.model_rotation_deg) & night.model_rotation_deg.le(night.upper_rotation_deg)
    print("overrides", overrides)
    print(night[["segment", "direction", "model_rotation_deg", "mean_rotation_deg", "sd_deg", "rms_error_deg",
                 "mean_sd_deg", "within_1sd"]].round(2).to_string())
    _, errors = calibration_check(model, REPO / REFERENCE, load_steps=12)
    rows = pd.DataFrame(calibration_rows(errors, tolerances))
    print(f"Panjabi 2001 rows passed: {int((rows.status == 'pass').sum())} of {len(rows)}; failing:")
    print(rows[rows.status != "pass"][["case", "quantity", "model", "reference"]].round(2).to_string())


if __name__ == "__main__":
    command, overrides = sys.argv[1], json.loads(sys.argv[2]) if len(sys.argv) > 2 else {}
    if command == "whiplash":
        whiplash(overrides)
    elif command == "moroney":
        moroney(overrides, sys.argv[3] if len(sys.argv) > 3 else "C3-C4")
    elif command == "calibration":
        calibration(overrides)
    else:
        raise SystemExit(f"unknown command {command!r}: expected whiplash, moroney or calibration")
