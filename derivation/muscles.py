#!/usr/bin/env python
"""Derive the spine_model muscle set (parameters and paths) from the OpenSim HYOID 1.2 neck model.

Usage::

    python -m derivation.muscles [--shared PATH] [--out DIR] [--quiet]

(default ``--shared <repo>/../shared``, ``--out <repo>/spine_model/model/data``). Writes ``muscles.csv``,
``muscle_paths.csv`` and ``muscle_provenance.yaml``. Deterministic: parameters are written as the
shortest repr of the .osim double, lengths rounded to 1e-7 m, so a rerun is byte-identical.

Input (read-only): ``shared/reference_sources/opensim_HYOID_Mortensen2018_neck/
HYOID_1.2_ScaledStrenght_UpdatedInertia.osim`` (the .osim that derivation/geometry.py uses) and,
through derivation.geometry, the T1 mesh that defines our origin.

What is read, per muscle of the ForceSet (72 Millard2012EquilibriumMuscle in HYOID 1.2):
max_isometric_force, optimal_fiber_length, tendon_slack_length, pennation_angle_at_optimal and the
GeometryPath. PathPoint: fixed location in its body. ConditionalPathPoint: kept when its coordinate's
default value lies in its range (kind "conditional", range recorded), dropped otherwise (listed in the
provenance). MovingPathPoint: x/y/z_location functions evaluated at the default coordinate values with
derivation.geometry.eval_osim_function (unsupported functions raise; kind "moving"). Wrap objects: any
non-empty WrapObjectSet or PathWrapSet stops the script (a straight-line path would silently be
wrong); HYOID 1.2 has none, so the polyline through the points is OpenSim's own path. (HYOID 1.2
has no conditional or moving points either: every point is a PathPoint.)

Pose and frame: identical to derivation.geometry (HYOID default pose, body frames composed down the
joint tree; ours = (x_os, -z_os, y_os); origin = centre of the T1 superior end plate); points are
global coordinates at t = 0. Bodies: skull, jaw -> C0; cerv1..cerv7 -> C1..C7; spine, ribcage,
scapulae, clavicles (welded to spine in HYOID) -> T1. The hyoid is not a body in HYOID 1.2: the
.osim itself defines the hyoid end of each hyoid muscle in the cerv1 or cerv3 frame, and those points
are kept on C1 / C3 (see the provenance, ``hyoid``). Left/right pairs (name, name_L) are mirror-
averaged about y = 0 like derivation.geometry's landmarks; the raw asymmetry is reported.

Resting state at the default pose: MTU length = path length, fibre length, pennation and passive
force with the rigid tendon of spine_model.laws.muscle (activation 0).
"""
from __future__ import annotations

import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from derivation import geometry as geo
from derivation.common import run
from spine_model.laws.muscle import MuscleParameters, muscle_force, rigid_tendon_fibre_kinematics
from spine_model.laws.muscle_paths import path_length

OSIM_REL = f"{geo.HYOID_REL}/{geo.OSIM_NAME}"

#: OpenSim body -> (our body, reason). Checked against the .osim joint types in map_checks().
BODY_MAP = {
    "skull": ("C0", "HYOID skull = our head C0"),
    "jaw": ("C0", "jaw: 0 kg in HYOID and welded to the skull (WeldJoint jawjnt): lumped into C0"),
    **{f"cerv{k}": (f"C{k}", f"HYOID cerv{k} = our C{k}") for k in range(1, 8)},
    "spine": ("T1", "HYOID spine (rigid thoracolumbar spine and rest of the body) -> T1: cervical-only model, "
                    "points on the upper thoracic spine ride rigidly on T1 as they ride on the rigid spine body "
                    "in HYOID"),
    **{b: ("T1", f"{b}: welded to spine in HYOID (WeldJoint {b}jnt): lumped into T1 (no rib or shoulder-"
                 "girdle motion, as in HYOID)")
       for b in ("ribcage", "rscapula", "lscapula", "rclavicle", "lclavicle")},
}
WELDED = {"jaw": "skull", "ribcage": "spine", "rscapula": "spine", "lscapula": "spine",
          "rclavicle": "spine", "lclavicle": "spine"}

#: ForceSet ObjectGroups of the .osim that describe function, not anatomy.
FUNCTIONAL_GROUPS = ("flexion", "extension", "lat_bending", "rotation_contra", "rotation_ipsi")
POINT_TAGS = ("PathPoint", "ConditionalPathPoint", "MovingPathPoint")
KIND = {"PathPoint": "fixed", "ConditionalPathPoint": "conditional", "MovingPathPoint": "moving"}
MIRROR = np.diag([1.0, -1.0, 1.0])

MUSCLE_COLUMNS = ["name", "group", "side", "max_isometric_force_N", "optimal_fibre_length_m",
                  "tendon_slack_length_m", "pennation_at_optimal_rad", "n_points", "included", "note", "source",
                  "function_groups", "mirror_of", "mtu_length_rest_m", "fibre_length_rest_m",
                  "normalised_fibre_length_rest", "pennation_rest_rad", "passive_force_rest_N"]
PATH_COLUMNS = ["muscle", "point_index", "body", "x_m", "y_m", "z_m", "osim_body", "osim_point_name", "kind", "source"]


# ----------------------------------------------------------------------------------------------
# Reading the .osim
# ----------------------------------------------------------------------------------------------
def _fmt_param(text: str) -> str:
    """A .osim number as the shortest repr of its double (exact, deterministic)."""
    return repr(float(text))


def _fmt(v: float, nd: int) -> str:
    return f"{round(float(v), nd) + 0.0:.{nd}f}"


def _socket_name(text: str, prefix: str) -> str:
    text = (text or "").strip()
    if not text.startswith(prefix):
        raise ValueError(f"socket {text!r}: expected a path starting with {prefix!r}")
    return text.rsplit("/", 1)[-1]


def line_index(text: str) -> dict:
    """Line numbers (1-based) of muscles, their path points and parameters, and of ObjectGroups.

    Returns {"muscles": {name: {"start", "end", "points": [(tag, name, line)], "params": {tag: line}}},
    "groups": {name: line}}. ElementTree has no line numbers; the .osim is one element per line.
    """
    lines = text.splitlines()
    out = {"muscles": {}, "groups": {}}
    open_re = re.compile(r'^\s*<(\w*Muscle\w*) name="([^"]+)">')
    point_re = re.compile(r'^\s*<(' + "|".join(POINT_TAGS) + r') name="([^"]*)">')
    param_re = re.compile(r"^\s*<(max_isometric_force|optimal_fiber_length|tendon_slack_length|"
                          r"pennation_angle_at_optimal)>")
    group_re = re.compile(r'^\s*<ObjectGroup name="([^"]+)">')
    current = None
    for k, line in enumerate(lines, start=1):
        m = open_re.match(line)
        if m and current is None:
            current = {"tag": m.group(1), "start": k, "points": [], "params": {}}
            out["muscles"][m.group(2)] = current
            continue
        if current is not None:
            if line.strip() == f"</{current['tag']}>":
                current["end"] = k
                current = None
                continue
            m = point_re.match(line)
            if m:
                current["points"].append((m.group(1), m.group(2), k))
            m = param_re.match(line)
            if m:
                current["params"][m.group(1)] = k
        m = group_re.match(line)
        if m:
            out["groups"][m.group(1)] = k
    return out


def wrap_objects(root: ET.Element) -> list:
    """Every wrap object of the model: (owner, tag, name) of WrapObjectSet children and PathWrap entries."""
    found = []
    for owner in root.iter():
        ws = owner.find("WrapObjectSet/objects")
        if ws is not None:
            found += [(owner.get("name") or owner.tag, w.tag, w.get("name")) for w in ws if isinstance(w.tag, str)]
    for gp in root.iter("GeometryPath"):
        pw = gp.find("PathWrapSet/objects")
        if pw is not None:
            found += [("GeometryPath", w.tag, w.get("name")) for w in pw if isinstance(w.tag, str)]
    return found


def parse_muscles(osim: Path) -> dict:
    """Muscles (in .osim order) with parameters and raw path points, plus ObjectGroups and line numbers."""
    text = osim.read_text(encoding="utf-8")
    lines = line_index(text)
    root = ET.fromstring(text).find("Model")
    fs = root.find("ForceSet")
    muscles = []
    for m in fs.find("objects"):
        if not isinstance(m.tag, str) or "Muscle" not in m.tag:
            continue
        name = m.get("name")
        li = lines["muscles"][name]
        pts_el = [p for p in m.find("GeometryPath/PathPointSet/objects") if isinstance(p.tag, str)]
        if [(p.tag, p.get("name")) for p in pts_el] != [(t, n) for t, n, _ in li["points"]]:
            raise ValueError(f"{name}: path points of the XML tree and the line index differ")
        points = []
        for p, (_, _, line) in zip(pts_el, li["points"]):
            if p.tag not in POINT_TAGS:
                raise NotImplementedError(f"{name}: path point type {p.tag}")
            d = {"tag": p.tag, "name": p.get("name"), "line": line,
                 "osim_body": _socket_name(p.findtext("socket_parent_frame"), "/bodyset/")}
            if p.tag in ("PathPoint", "ConditionalPathPoint"):
                d["location"] = geo._vec(p.findtext("location"))
            if p.tag == "ConditionalPathPoint":
                d["coordinate"] = _socket_name(p.findtext("socket_coordinate"), "/jointset/")
                d["range"] = geo._vec(p.findtext("range"))
            if p.tag == "MovingPathPoint":
                d["functions"] = {}
                for ax in "xyz":
                    loc = p.find(f"{ax}_location")
                    fn = [c for c in loc if isinstance(c.tag, str)] if loc is not None else []
                    if not fn:
                        raise NotImplementedError(f"{name}/{d['name']}: MovingPathPoint without {ax}_location")
                    coord = _socket_name(p.findtext(f"socket_{ax}_coordinate"), "/jointset/")
                    d["functions"][ax] = (fn[0], coord)
            points.append(d)
        muscles.append({
            "name": name, "type": m.tag, "lines": li, "points": points,
            "applies_force": (m.findtext("appliesForce") or "true").strip() == "true",
            "max_isometric_force": m.findtext("max_isometric_force"),
            "optimal_fiber_length": m.findtext("optimal_fiber_length"),
            "tendon_slack_length": m.findtext("tendon_slack_length"),
            "pennation_angle_at_optimal": m.findtext("pennation_angle_at_optimal") or "0",
        })
    groups = {}
    for g in fs.findall("groups/ObjectGroup"):
        groups[g.get("name")] = {"members": (g.findtext("members") or "").split(), "line": lines["groups"][g.get("name")]}
    return {"muscles": muscles, "groups": groups, "wrap_objects": wrap_objects(root)}


# ----------------------------------------------------------------------------------------------
# Evaluation in our frame
# ----------------------------------------------------------------------------------------------
def point_location(pt: dict, q: dict) -> tuple[np.ndarray, bool]:
    """Location [m] of a path point in its OpenSim body frame at coordinates ``q`` and whether it is active."""
    if pt["tag"] == "PathPoint":
        return pt["location"], True
    if pt["tag"] == "ConditionalPathPoint":
        lo, hi = pt["range"]
        return pt["location"], bool(lo <= q[pt["coordinate"]] <= hi)
    loc = np.array([geo.eval_osim_function(fn, q[coord]) for fn, coord in
                    (pt["functions"][ax] for ax in "xyz")])
    return loc, True


def map_checks(model: dict) -> None:
    """Check that the lumped OpenSim bodies are welded as BODY_MAP says and every body is mapped."""
    joints = {j["child"]: j for j in model["joints"]}
    for child, parent in WELDED.items():
        j = joints[child]
        if j["type"] != "WeldJoint" or j["parent"] != parent:
            raise ValueError(f"{child}: expected a WeldJoint to {parent}, found {j['type']} to {j['parent']}")
    missing = set(model["bodies"]) - set(BODY_MAP)
    if missing:
        raise ValueError(f"OpenSim bodies without a spine_model body: {sorted(missing)}")


def group_of(name: str, groups: dict) -> tuple[str, list]:
    """Anatomical ObjectGroup and functional groups of a muscle (left muscles: those of the right one
    when the .osim lists only the right-side name)."""
    base = name[:-2] if name.endswith("_L") else name
    anat = [g for g, d in groups.items() if g not in FUNCTIONAL_GROUPS and (name in d["members"] or base in d["members"])]
    if len(anat) != 1:
        raise ValueError(f"{name}: expected exactly one anatomical ObjectGroup, found {anat}")
    func = [g for g, d in groups.items() if g in FUNCTIONAL_GROUPS and (name in d["members"] or base in d["members"])]
    return anat[0], func


def derive(shared: Path) -> dict:
    """Whole derivation: rows of muscles.csv / muscle_paths.csv plus diagnostics."""
    geo_res = geo.derive(shared)  # same pose, frame and origin as the geometry tables
    data = geo_res["data"]
    model, body_X = data["model"], data["body_X"]
    q = dict(model["coord_defaults"])
    origin = geo_res["origin_unshifted"]
    map_checks(model)
    osim = shared / OSIM_REL
    parsed = parse_muscles(osim)
    if parsed["wrap_objects"]:
        raise NotImplementedError(f"wrap objects present, straight-line paths would be wrong: {parsed['wrap_objects']}")
    groups = parsed["groups"]

    muscles, dropped = [], []
    for m in parsed["muscles"]:
        pts = []
        for pt in m["points"]:
            loc, active = point_location(pt, q)
            if not active:
                dropped.append({"muscle": m["name"], "point": pt["name"], "line": pt["line"],
                                "coordinate": pt["coordinate"], "range": pt["range"].tolist(),
                                "default_value": q[pt["coordinate"]]})
                continue
            R, t = geo.global_rotation_translation(body_X[pt["osim_body"]])
            pts.append({**pt, "xyz_raw": R @ loc + t - origin, "body": BODY_MAP[pt["osim_body"]][0]})
        group, func = group_of(m["name"], groups)
        muscles.append({**m, "path": pts, "group": group, "function_groups": func,
                        "side": "left" if m["name"].endswith("_L") else "right"})

    # --- left/right pairs: check, then mirror-average -------------------------------------------
    by_name = {m["name"]: m for m in muscles}
    pair_asym, param_fields = {}, ("max_isometric_force", "optimal_fiber_length", "tendon_slack_length",
                                   "pennation_angle_at_optimal")
    for m in muscles:
        m["mirror_of"] = m["name"][:-2] if m["side"] == "left" else m["name"] + "_L"
        if m["mirror_of"] not in by_name:
            raise ValueError(f"{m['name']}: no mirror muscle {m['mirror_of']}")
    for m in muscles:
        if m["side"] != "right":
            continue
        other = by_name[m["mirror_of"]]
        if [p["body"] for p in m["path"]] != [p["body"] for p in other["path"]]:
            raise ValueError(f"{m['name']} / {other['name']}: bodies of the path points differ")
        for f in param_fields:
            if float(m[f]) != float(other[f]):
                raise ValueError(f"{m['name']} / {other['name']}: {f} differs")
        a = np.array([p["xyz_raw"] for p in m["path"]])
        b = np.array([p["xyz_raw"] for p in other["path"]]) @ MIRROR
        dist = np.linalg.norm(a - b, axis=1)
        pair_asym[m["name"]] = {"max_m": float(dist.max()), "point_index": int(np.argmax(dist))}
        mean = 0.5 * (a + b)
        for p, x in zip(m["path"], mean):
            p["xyz"] = x
        for p, x in zip(other["path"], mean @ MIRROR):
            p["xyz"] = x
    # sides: the left muscle lies on +y (ours: y left)
    for m in muscles:
        ymean = float(np.mean([p["xyz"][1] for p in m["path"]]))
        if (ymean > 0) != (m["side"] == "left"):
            raise ValueError(f"{m['name']}: side {m['side']} but mean y = {ymean:.4f} m")

    # --- inclusion and resting state --------------------------------------------------------------
    for m in muscles:
        params = MuscleParameters(float(m["max_isometric_force"]), float(m["optimal_fiber_length"]),
                                  float(m["tendon_slack_length"]), float(m["pennation_angle_at_optimal"]))
        bodies = [p["body"] for p in m["path"]]
        reasons = []
        if not m["applies_force"]:
            reasons.append("appliesForce false in the .osim")
        if len(bodies) < 2:
            reasons.append(f"only {len(bodies)} active path point(s) at the default pose")
        if len(set(bodies)) < 2:
            reasons.append(f"all path points on {bodies[0]} after the body mapping: no force on the model")
        if not (params.max_isometric_force > 0 and params.optimal_fibre_length > 0
                and params.tendon_slack_length >= 0 and 0 <= params.pennation_at_optimal < np.pi / 2):
            reasons.append("non-physical parameters")
        m["included"] = not reasons
        pts = np.array([p["xyz"] for p in m["path"]])
        L = path_length(pts) if len(pts) >= 2 else float("nan")
        lm, _, alpha = rigid_tendon_fibre_kinematics(L, 0.0, params)
        m["rest"] = {"mtu_length": L, "slack": bool(L <= params.tendon_slack_length),
                     "fibre_length": float(lm), "normalised_fibre_length": float(lm) / params.optimal_fibre_length,
                     "pennation": float(alpha), "passive_force": float(muscle_force(L, 0.0, 0.0, params))}
        m["note"] = muscle_note(m, reasons)
    return {"geometry": geo_res, "muscles": muscles, "groups": groups, "dropped_points": dropped,
            "pair_asymmetry": pair_asym, "parsed": parsed, "origin": origin}


def muscle_note(m: dict, reasons: list) -> str:
    """One-line note: exclusion reasons, lumping of OpenSim bodies, the hyoid end, resting state."""
    parts = []
    if reasons:
        parts.append("EXCLUDED: " + "; ".join(reasons))
    lumped = []
    for ob in dict.fromkeys(p["osim_body"] for p in m["path"]):
        ours = BODY_MAP[ob][0]
        if not (ob.startswith("cerv") or ob == "skull"):
            n = sum(p["osim_body"] == ob for p in m["path"])
            lumped.append(f"{ob} ({n} pt) -> {ours}")
    if lumped:
        parts.append("lumped: " + ", ".join(lumped))
    if m["group"] == "hyoid":
        hy = [(i, p) for i, p in enumerate(m["path"]) if p["osim_body"].startswith("cerv")]
        if len(hy) != 1:
            raise ValueError(f"{m['name']}: expected one hyoid-end point on a cerv body, found {len(hy)}")
        i, p = hy[0]
        parts.append(f"hyoid end = point {i}, defined by the .osim in the {p['osim_body']} frame (HYOID 1.2 has no "
                     f"hyoid body): kept on {p['body']} as in the source")
    if m["rest"]["slack"]:
        parts.append("tendon slack at the default pose (MTU shorter than tendon_slack_length): no passive force at rest")
    return "; ".join(parts)


# ----------------------------------------------------------------------------------------------
# Output
# ----------------------------------------------------------------------------------------------
def muscle_rows(res: dict) -> list:
    rows = []
    for m in res["muscles"]:
        li = m["lines"]
        src = (f"{geo.OSIM_NAME} lines {li['start']}-{li['end']} ({m['type']} {m['name']}: max_isometric_force l. "
               f"{li['params']['max_isometric_force']}, optimal_fiber_length l. {li['params']['optimal_fiber_length']}, "
               f"tendon_slack_length l. {li['params']['tendon_slack_length']}, pennation_angle_at_optimal l. "
               f"{li['params'].get('pennation_angle_at_optimal', 'absent (0)')}); group: ObjectGroup {m['group']} "
               f"l. {res['groups'][m['group']]['line']}")
        r = m["rest"]
        rows.append([m["name"], m["group"], m["side"], _fmt_param(m["max_isometric_force"]),
                     _fmt_param(m["optimal_fiber_length"]), _fmt_param(m["tendon_slack_length"]),
                     _fmt_param(m["pennation_angle_at_optimal"]), len(m["path"]), "true" if m["included"] else "false",
                     m["note"], src, ";".join(m["function_groups"]), m["mirror_of"],
                     _fmt(r["mtu_length"], 7), _fmt(r["fibre_length"], 7), _fmt(r["normalised_fibre_length"], 6),
                     _fmt(r["pennation"], 6), _fmt(r["passive_force"], 6)])
    return rows


def path_rows(res: dict) -> list:
    rows = []
    for m in res["muscles"]:
        for i, p in enumerate(m["path"]):
            src = f"{geo.OSIM_NAME} l. {p['line']}: {p['tag']} of {m['name']} in /bodyset/{p['osim_body']}"
            if p["tag"] == "ConditionalPathPoint":
                src += f", active for {p['coordinate']} in [{p['range'][0]:g}, {p['range'][1]:g}]"
            if p["tag"] == "MovingPathPoint":
                src += ", location functions evaluated at the default coordinates"
            src += f"; default pose; mirror-averaged with {m['mirror_of']}"
            rows.append([m["name"], i, p["body"], *map(geo.fmt_length, p["xyz"]), p["osim_body"], p["name"],
                         KIND[p["tag"]], src])
    return rows


def summary(res: dict) -> dict:
    inc = [m for m in res["muscles"] if m["included"]]
    ln = {m["name"]: round(m["rest"]["normalised_fibre_length"], 6) for m in inc}
    fp = {m["name"]: round(m["rest"]["passive_force"], 6) + 0.0 for m in inc}
    worst = max(res["pair_asymmetry"].items(), key=lambda kv: kv[1]["max_m"])
    kinds = {}
    for m in res["muscles"]:
        for p in m["path"]:
            kinds[KIND[p["tag"]]] = kinds.get(KIND[p["tag"]], 0) + 1
    return {
        "n_muscles_osim": len(res["muscles"]), "n_included": len(inc),
        "excluded": {m["name"]: m["note"] for m in res["muscles"] if not m["included"]},
        "n_path_points": sum(len(m["path"]) for m in res["muscles"]), "point_kinds": kinds,
        "normalised_fibre_length_rest_min": min(ln.values()), "normalised_fibre_length_rest_min_muscle": min(ln, key=ln.get),
        "normalised_fibre_length_rest_max": max(ln.values()), "normalised_fibre_length_rest_max_muscle": max(ln, key=ln.get),
        "n_fibre_longer_than_optimal": sum(v > 1.0 for v in ln.values()),
        "total_passive_force_rest_N": round(sum(m["rest"]["passive_force"] for m in inc), 6),
        "muscles_with_passive_force_rest_N": {k: v for k, v in fp.items() if v > 0},
        "slack_tendon_at_rest": [m["name"] for m in inc if m["rest"]["slack"]],
        "fibre_below_0.8_optimal_at_rest": {k: v for k, v in ln.items() if v < 0.8},
        "fibre_above_1.1_optimal_at_rest": {k: v for k, v in ln.items() if v > 1.1},
        "worst_left_right_asymmetry_m": round(worst[1]["max_m"], 7) + 0.0, "worst_left_right_asymmetry_pair": worst[0],
        "worst_left_right_asymmetry_point_index": worst[1]["point_index"],
    }


def provenance(res: dict, shared: Path) -> dict:
    hdir = shared / geo.HYOID_REL
    files = [hdir / "README.md", hdir / geo.OSIM_NAME, hdir / "Geometry" / "tlspine.vtp"]
    s = summary(res)
    groups = res["groups"]
    hyoid_rows = {m["name"]: next(p["body"] for p in m["path"] if p["osim_body"].startswith("cerv"))
                  for m in res["muscles"] if m["group"] == "hyoid"}
    return {
        "description": "Muscle set of spine_model (parameters, paths at the default pose, resting state) derived "
                       "from the 72 muscles of the OpenSim HYOID 1.2 head-neck model.",
        "generated_by": "derivation/muscles.py (deterministic; rerun reproduces the files byte for byte)",
        "outputs": ["spine_model/model/data/muscles.csv", "spine_model/model/data/muscle_paths.csv",
                    "spine_model/model/data/muscle_provenance.yaml"],
        "source": {
            "model": "HYOID 1.2 (HYOID_1.2_ScaledStrenght_UpdatedInertia.osim, OpenSim 4.0 format), ForceSet",
            "citation": "Mortensen JD, Vasavada AN, Merryweather AS (2018) The inclusion of hyoid muscles improve "
                        "moment generating capacity and dynamic simulations in musculoskeletal models of the head "
                        "and neck. PLoS ONE 13(6):e0199912; base model Vasavada AN, Li S, Delp SL (1998) Spine "
                        "23(4):412-422",
            "repository": "MyoHub/myoconverter, folder models/osim/Neck6D/",
            "commit": geo.source_commit(hdir / "README.md"),
            "licence": "MIT (model, LICENSE_model_MIT.txt, copyright 2018); myoconverter repository Apache-2.0",
            "files": [{"path": str(f.relative_to(shared)), "sha1": geo.sha1_file(f)} for f in files],
            "note": "tlspine.vtp is read (through derivation/geometry.py) only for the origin (T1 superior "
                    "end-plate centre)",
        },
        "columns": {
            "muscles.csv": {
                "name": ".osim muscle name", "group": "anatomical ObjectGroup of the .osim ForceSet (left muscles: "
                "group of the right-side name when the .osim lists only that)",
                "side": "right (no suffix, OpenSim +z) / left (suffix _L); checked: left muscles lie at y > 0",
                "max_isometric_force_N": ".osim max_isometric_force [N]",
                "optimal_fibre_length_m": ".osim optimal_fiber_length [m]",
                "tendon_slack_length_m": ".osim tendon_slack_length [m]",
                "pennation_at_optimal_rad": ".osim pennation_angle_at_optimal [rad]",
                "n_points": "active path points at the default pose", "included": "true / false (see note)",
                "note": "exclusion reason, lumped OpenSim bodies, hyoid end, resting-state remarks",
                "source": ".osim lines of the muscle and of its parameters and group",
                "function_groups": "functional ObjectGroups of the .osim (flexion, extension, lat_bending, "
                                   "rotation_contra, rotation_ipsi); semicolon-separated",
                "mirror_of": "the left/right partner",
                "mtu_length_rest_m": "path length at the default pose [m]",
                "fibre_length_rest_m": "fibre length with the rigid tendon, sqrt((l_MTU - l_Ts)^2 + (l_opt sin "
                                       "alpha_opt)^2) [m] (spine_model.laws.muscle.rigid_tendon_fibre_kinematics)",
                "normalised_fibre_length_rest": "fibre_length_rest_m / optimal_fibre_length_m [-]",
                "pennation_rest_rad": "pennation angle at rest [rad]",
                "passive_force_rest_N": "passive MTU force at rest, activation 0, rigid tendon [N] "
                                        "(spine_model.laws.muscle.muscle_force)",
            },
            "muscle_paths.csv": {
                "muscle": "muscle name", "point_index": "0-based order along the path (origin first, as in the "
                "PathPointSet)", "body": "spine_model body carrying the point", "x_m, y_m, z_m":
                "global position in our frame at t = 0 (default pose) [m]; the builder's body frames are parallel "
                "to the global frame at the body CG (bodies.csv), so local = global - CG",
                "osim_body": "OpenSim parent frame of the point", "osim_point_name": ".osim point name (verbatim; "
                "HYOID reuses names, e.g. every hyoid muscle's points are digastricpost-P1/P2)",
                "kind": "fixed (PathPoint) / conditional (ConditionalPathPoint) / moving (MovingPathPoint)",
                "source": ".osim line of the point element",
            },
        },
        "frame_and_pose": "as derivation/geometry.py (spine_model/model/data/geometry_provenance.yaml): HYOID default "
                          "pose, ours = (x_os, -z_os, y_os), origin at the T1 superior end-plate centre; origin in "
                          f"OpenSim ground {[round(float(v), 7) + 0.0 for v in geo.OS_TO_OURS.T @ res['origin']]} m",
        "body_map": {ob: {"ours": ours, "reason": why} for ob, (ours, why) in BODY_MAP.items()},
        "body_map_simplification": "our model is cervical only (C0-C7 on T1): everything below C7 (the HYOID spine "
                                   "body and the ribcage, scapulae and clavicles welded to it) is T1. In HYOID these "
                                   "are one rigid body too, so the lumping changes nothing relative to the source; it "
                                   "does fix the shoulder girdle to T1 (trapezius, levator scapulae, "
                                   "sternocleidomastoid, scalenes, infrahyoids and the thoracic origins of splenius, "
                                   "semispinalis, longissimus and longus colli act from T1).",
        "hyoid": {
            "fact": "HYOID 1.2 has no hyoid body (15 bodies: spine, ribcage, scapulae, clavicles, cerv7..cerv1, skull, "
                    "jaw). The .osim defines the hyoid end of every hyoid-group muscle (ObjectGroup hyoid, l. "
                    f"{groups['hyoid']['line']}) as a point fixed in a vertebra frame: cerv1 for digastric_ant, "
                    "geniohyoid, mylohyoid (post, ant), stylohyoid (lat, med); cerv3 for digastric_post, sternohyoid, "
                    "sternothyroid, omohyoid. The other end is on the skull (mandible points are on skull, the jaw "
                    "carries no point) or on the ribcage.",
            "choice": "keep the source's attachment: hyoid-end points stay on the vertebra the .osim puts them on "
                      "(cerv1 -> C1, cerv3 -> C3). No point is moved and no body is added.",
            "why": "it is the .osim's own (published, MIT) modelling of the hyoid and adds no distortion relative to "
                   "it; excluding the hyoid muscles would remove 20 of the 72 muscles and the anterior flexors whose "
                   "inclusion is the point of the HYOID model (paper title); attaching the hyoid points to any other "
                   "body (e.g. the skull or the mandible) would be a new, unsourced choice. Caveat: anatomically the "
                   "hyoid floats, so in the real neck the suprahyoid and infrahyoid muscles act in series from the "
                   "skull/mandible to the sternum; here (as in HYOID) suprahyoids act between C0 and C1, infrahyoids "
                   "between T1 and C3 and digastric_post between C0 and C3.",
            "per_muscle_hyoid_end_body": hyoid_rows,
        },
        "paper_groups": {
            "paper": "seed paper: 'The most essential muscle groups, such as fascicles of the erector spinae and "
                     "multifidus, are integrated.'",
            "erector_spinae": {"present": True, "osim_group": f"ObjectGroup erectorspinae (l. "
                               f"{groups['erectorspinae']['line']})", "members": groups["erectorspinae"]["members"],
                               "remark": "longissimus capitis (C6 -> skull), longissimus cervicis (thorax -> C4), "
                                         "iliocostalis cervicis (ribs -> C5), each left and right; spinalis "
                                         "(cervicis / capitis) is not in the .osim"},
            "multifidus": {"present": False, "osim_group": f"ObjectGroup multifidus (l. "
                           f"{groups['multifidus']['line']}) exists and is EMPTY",
                           "related_present": "semispinalis capitis / cervicis (ObjectGroup semispinalis, l. "
                                              f"{groups['semispinalis']['line']}; transversospinalis like the "
                                              "multifidus) are present"},
            "other_sources_checked": {
                "myo_sim_MyoTorso/torso": "210 muscles of Christophy 2012 (MyoBack): MF_m1..m5 multifidus, LTpT, LTpL "
                                          "(longissimus), IL (iliocostalis) attach to the sacrum, L1-L5 and the rigid "
                                          "thorax (torso body, T1-T12 + ribs); none reaches C0-C7, so no cervical "
                                          "multifidus or erector spinae fascicle for the neck.",
                "myo_sim_MyoTorso/neck_branch_MyoHead/myohead.xml": "MJCF conversion of the same HYOID model (same 72 "
                                                                   "muscles); nothing new.",
                "myo_sim_MyoTorso/head": "simple 2-DOF head attachment, no muscles.",
                "kinematicPassengerModel_Christophy2012_Mortensen": "Mortensen2014_rigidTorso.osim: the same 72 muscle "
                                                                    "names (rescaled model), its multifidus ObjectGroup "
                                                                    "is empty as well; the Christophy and passenger "
                                                                    ".osim files have no muscles.",
            },
            "decision": "no muscle added: cervical multifidus has no source here (missing, reported).",
        },
        "path_treatment": {
            "wrap_objects": "none in the .osim (every WrapObjectSet is empty, no GeometryPath has a PathWrapSet); the "
                            "script stops if any appear. The straight-segment polyline is therefore OpenSim's path.",
            "conditional_points": "none in HYOID 1.2. Rule: kept when the coordinate default lies in the range, "
                                  "dropped otherwise (a fixed-point path cannot switch)",
            "moving_points": "none in HYOID 1.2. Rule: x/y/z functions evaluated at the default coordinates",
            "dropped_conditional_points": res["dropped_points"],
            "via_points": "consecutive points on the same spine_model body are kept (their segment is internal to "
                          "the body, its length constant); spine_model.laws.muscle_paths gives the point forces",
        },
        "symmetry": {
            "method": "left/right pairs (name, name_L) have identical parameters and body sequences (checked); each "
                      "right point p_R and its partner p_L are replaced by m = (p_R + M p_L)/2 and M m, M = diag(1, "
                      "-1, 1), like the landmark symmetrisation of derivation.geometry (a sagittal load must not excite "
                      "lateral motion); the change per point is half the raw asymmetry",
            "raw_asymmetry": "distance |p_R - M p_L| before averaging, max over the points of each pair [m]",
            "per_pair_max_raw_asymmetry_m": {k: round(v["max_m"], 7) + 0.0 for k, v in res["pair_asymmetry"].items()},
        },
        "rest_state": {
            "pose": "default pose (t = 0), activation 0, velocity 0, rigid tendon (spine_model.laws.muscle; the .osim "
                    "itself uses compliant tendons, ignore_tendon_compliance false, so OpenSim's equilibrium "
                    "fibre at rest is shorter by the tendon stretch under the resting force, zero where that force is "
                    "zero)",
            "passive_curve": "spine_model.laws.muscle FIBRE_FORCE_LENGTH_CURVE (OpenSim default FiberForceLengthCurve, "
                             "flagged unverified there): zero at and below the optimal fibre length",
        },
        "summary": s,
        "caveats": [
            "Straight lines between points, as in the .osim: two-point muscles (e.g. sternocleidomastoid, "
            "splenius, semispinalis) may pass through bone or soft tissue in large rotations (not checked); HYOID "
            "has no via points or wrapping for them.",
            "digastric_ant (and _L) is 14 mm long at rest in the .osim (skull point to its cerv1 hyoid point), "
            "so its fibre sits at 0.65 optimal length, on the steep ascending limb; kept as in the source.",
            "Several tendon slack lengths give a resting fibre length of exactly the optimal one (Mylohyoid_Post "
            "1.000001, longissi_cap_sklc6 0.9998): consistent with the path lengths evaluated here being those of "
            "the pose in which the .osim parameters were set.",
            "The rigid tendon and the curves of spine_model.laws.muscle are this model's; HYOID simulates compliant tendons.",
            "Shoulder girdle and rib cage are rigid with T1 (as in HYOID).",
        ],
    }


def write_outputs(res: dict, shared: Path, out: Path) -> None:
    import yaml

    out.mkdir(parents=True, exist_ok=True)
    geo._write_csv(out / "muscles.csv", MUSCLE_COLUMNS, muscle_rows(res))
    geo._write_csv(out / "muscle_paths.csv", PATH_COLUMNS, path_rows(res))
    text = yaml.safe_dump(provenance(res, shared), sort_keys=False, allow_unicode=True, width=100)
    (out / "muscle_provenance.yaml").write_text(text, encoding="utf-8")


def print_summary(res: dict) -> None:
    s = summary(res)
    print(f"muscles in the .osim: {s['n_muscles_osim']}, included: {s['n_included']}, excluded: {len(s['excluded'])}")
    for k, v in s["excluded"].items():
        print(f"  excluded {k}: {v}")
    print(f"path points: {s['n_path_points']} {s['point_kinds']}")
    print(f"resting normalised fibre length: {s['normalised_fibre_length_rest_min']:.3f} "
          f"({s['normalised_fibre_length_rest_min_muscle']}) .. {s['normalised_fibre_length_rest_max']:.3f} "
          f"({s['normalised_fibre_length_rest_max_muscle']}); > 1 in {s['n_fibre_longer_than_optimal']} muscles")
    print(f"total resting passive force: {s['total_passive_force_rest_N']:.2f} N")
    print(f"slack tendons at rest: {s['slack_tendon_at_rest']}")
    print(f"worst left/right asymmetry: {s['worst_left_right_asymmetry_m'] * 1e3:.2f} mm "
          f"({s['worst_left_right_asymmetry_pair']}, point {s['worst_left_right_asymmetry_point_index']})")
    print("name                   group          L_MTU[mm] l~_M   F_pass[N]")
    for m in res["muscles"]:
        r = m["rest"]
        print(f"{m['name']:22s} {m['group']:14s} {r['mtu_length'] * 1e3:8.1f} {r['normalised_fibre_length']:6.3f} "
              f"{r['passive_force']:8.2f}")


def main(argv=None) -> int:
    return run(__doc__, derive, write_outputs, print_summary, argv)


if __name__ == "__main__":
    sys.exit(main())
