#!/usr/bin/env python
"""Derive the thoracolumbar erector spinae and multifidus of spine_model from MyoTorso (MuJoCo MJCF).

Usage::

    python -m derivation.thoracolumbar_muscles [--shared PATH] [--out DIR] [--quiet]

(default ``--shared <repo>/../shared``, ``--out <repo>/spine_model/model/data``). Writes
``thoracolumbar_muscles.csv`` (columns of muscles.csv), ``thoracolumbar_muscle_paths.csv`` (columns of
muscle_paths.csv) and ``thoracolumbar_muscle_provenance.yaml``. Deterministic: lengths rounded to
1e-7 m, forces to 1e-6 N, as in derivation/muscles.py, so a rerun is byte-identical.

Sources (read-only, under ``shared/reference_sources/myo_sim_MyoTorso``, Apache-2.0)
-------------------------------------------------------------------------------------
* ``torso/assets/myotorso_chain.xml``: kinematic tree sacrum -> lumbar5 .. lumbar1 -> torso (rigid
  T1-T12 + rib cage) with the muscle sites (pos in the body frame, m).
* ``torso/assets/myotorso_assets.xml``: one ``<spatial>`` tendon per muscle (ordered site path, wrap
  geoms with side sites) and one ``<general>`` muscle actuator (``lengthrange``, ``gainprm``, ``dynprm``).
  Muscles read: iliocostalis ``IL_*`` (24), longissimus ``LTpT_*`` (42) and ``LTpL_*`` (10), multifidus
  ``MF_*`` (50); names kept. The other actuators (psoas, quadratus lumborum, obliques, rectus
  abdominis) are not read.
* Through derivation/thoracolumbar_geometry.py (imported): the MJCF body-frame composition and the
  similarity transform (scale 1/0.87, rotation, translation) that maps MyoTorso onto our T1, and the
  registered vertebra meshes / landmarks (vertebral body centres) of the thoracolumbar tables.

Method
------
Points: each site is composed down the chain exactly like the vertebra meshes (``element_frame``) and
mapped with the same registration p_ours = s R p_mjcf + t (global, t = 0, x anterior, y left, z
superior). Wrap geoms of a tendon (cylinders, spheres with side sites) are ignored and the sites kept
(straight segments, as derivation/muscles.py does for OpenSim paths); at the default pose the wrapped
MuJoCo length exceeds the straight site path by at most 1.2 mm (provenance ``wrapping``).

Bodies: MJCF ``sacrum`` -> sacrum, ``lumbarN`` -> LN. ``torso`` points are split over T1-T12: the end
point of an ``IL_Rn`` / ``LTpT_Rn`` (rib n) or ``LTpT_Tn`` (transverse process of Tn) muscle goes to Tn
(a rib rides on the vertebra of the same number); every other torso point (via points of the path over
the back of the rib cage) goes to the thoracic vertebra whose body centre (midpoint of its end-plate
centres) is nearest. The rule used is written in each path row's ``source``.

Parameters (MuJoCo muscle, gainprm = [range0, range1, force, scale, lmin, lmax, vmax, fpmax, fvmax]):
F0 = force; L0 = (LR1 - LR0) / (range1 - range0); LT = LR0 - range0 L0, with [LR0, LR1] = lengthrange
(MuJoCo's normalised length l~ = range0 + (L - LR0) / L0 = (L - LT) / L0, rigid tendon). Lengths are
scaled by the registration scale s (= 1/0.87) like the path, so the normalised fibre length of every
pose is unchanged; forces are not scaled. For most muscles these formula values are not physical (LT <
0, or left and right differ several-fold), so per left/right pair: where both sides are physical and
agree within PARAM_AGREEMENT, L0 and LT are the pair means (class ``source``); otherwise (class
``fallback``, an ASSUMPTION) LT = 0 and L0 = L_rest / l~0, with l~0 the source's resting normalised
fibre length (pair mean over the sides whose resting length lies inside their lengthrange; 1 if
none). Pennation 0 (MuJoCo has none). Left/right points and forces are mirror-averaged about y = 0
(a source left point lying on the right side is replaced by the mirrored right point).

Resting state: MTU length = path length, fibre length, pennation and passive force with the rigid
tendon of spine_model.laws.muscle (activation 0), as in derivation/muscles.py.
"""
from __future__ import annotations

import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np


from derivation import geometry as dg, muscles as dm, thoracolumbar_geometry as tlg
from derivation.common import run

from spine_model.laws.muscle import MuscleParameters, muscle_force, rigid_tendon_fibre_kinematics
from spine_model.laws.muscle_paths import path_length

MYO_REL, CHAIN, ASSETS = tlg.MYO_REL, tlg.CHAIN, tlg.ASSETS
CHAIN_NAME, ASSETS_NAME = Path(CHAIN).name, Path(ASSETS).name
MUSCLE_COLUMNS, PATH_COLUMNS, MIRROR = dm.MUSCLE_COLUMNS, dm.PATH_COLUMNS, dm.MIRROR
OUTPUTS = ["thoracolumbar_muscles.csv", "thoracolumbar_muscle_paths.csv", "thoracolumbar_muscle_provenance.yaml"]

#: actuator name -> (prefix, level, side); only these muscles are read
MUSCLE_RE = re.compile(r"^(IL|LTpT|LTpL|MF)_(.+)_([rl])$")
GROUP = {"IL": "iliocostalis", "LTpT": "longissimus", "LTpL": "longissimus", "MF": "multifidus"}
#: level named in the muscle name: IL_R5 / LTpT_R5 = rib 5, LTpT_T5 = transverse process of T5
NAMED_LEVEL_RE = re.compile(r"^(?:IL|LTpT)_([RT])(\d+)_[rl]$")
BODY_OF = {"sacrum": "sacrum", **{f"lumbar{i}": f"L{i}" for i in range(1, 6)}}
TORSO = "torso"
THORACIC = [f"T{i}" for i in range(1, 13)]
CHAIN_ORDER = ["sacrum"] + [f"L{i}" for i in range(5, 0, -1)] + [f"T{i}" for i in range(12, 0, -1)]
PARAM_AGREEMENT = 1.25
"""Largest left/right ratio of L0 and of L0 + LT (formula values) for a pair to keep the source's split."""
SIGN_ERROR_MIN_Y = 1e-3
"""m: a left point whose unmirrored copy is closer to its right partner than its mirror image, and which
lies more than this off the mid-plane, is a source sign error (z of the left site not negated)."""
FORCE_DECIMALS, LENGTH_DECIMALS = 6, 7


def _floats(text: str | None, what: str, n: int) -> np.ndarray:
    if text is None:
        raise ValueError(what + ": attribute missing")
    v = np.array(text.split(), dtype=float)
    if len(v) < n:
        raise ValueError(f"{what}: expected at least {n} numbers, got {text!r}")
    return v


# ----------------------------------------------------------------------------------------------
# Reading the MJCF files
# ----------------------------------------------------------------------------------------------
def load_sites(chain_path: Path) -> dict:
    """Every site of the chain: MJCF body, local pos, position in the MuJoCo world (composed from the
    identity at ``sacrum`` with derivation.thoracolumbar_geometry.element_frame, as the meshes) and line."""
    lines = {}
    for k, line in enumerate(chain_path.read_text(encoding="utf-8").splitlines(), start=1):
        for name in re.findall(r'<site\s+name="([^"]+)"', line):
            if name in lines:
                raise ValueError(f"{chain_path}: site {name} defined twice (lines {lines[name]}, {k})")
            lines[name] = k
    sites = {}

    def walk(el, X):
        for b in el.findall("body"):
            Xb = X @ tlg.element_frame(b)
            for s in b.findall("site"):
                name = s.get("name")
                if name not in lines:
                    raise ValueError(f"{chain_path}: site {name!r} not found in the line index")
                local = np.array(s.get("pos", "0 0 0").split(), dtype=float)
                sites[name] = {"body": b.get("name"), "local": local, "mj": Xb[:3, :3] @ local + Xb[:3, 3],
                               "line": lines[name]}
            walk(b, Xb)

    walk(ET.parse(chain_path).getroot(), np.eye(4))
    return sites


def load_muscles(assets_path: Path) -> dict:
    """Spatial tendons (site / wrap-geom sequence with line numbers) and the muscle actuators on them
    (attributes resolved against their default class), in file order."""
    text = assets_path.read_text(encoding="utf-8")
    tendon_lines, act_lines, cur = {}, {}, None
    for k, line in enumerate(text.splitlines(), start=1):
        m = re.search(r'<spatial\b[^>]*\bname="([^"]+)"', line)
        if m:
            cur = {"start": k, "items": []}
            tendon_lines[m.group(1)] = cur
            continue
        if cur is not None:
            if "</spatial>" in line:
                cur["end"] = k
                cur = None
                continue
            for tag, attr in (("site", "site"), ("geom", "geom")):
                m = re.search(rf'<{tag}\s+{attr}="([^"]+)"', line)
                if m:
                    cur["items"].append((tag, m.group(1), k))
        m = re.search(r'<general\b[^>]*\bname="([^"]+)"', line)
        if m:
            act_lines[m.group(1)] = k
    root = ET.fromstring(text)
    defaults = {}
    for d in root.iter("default"):
        g = d.find("general")
        if d.get("class") and g is not None:
            defaults[d.get("class")] = g
    tendons = {}
    for sp in root.iter("spatial"):
        name = sp.get("name")
        items = [(c.tag, c.get("site") if c.tag == "site" else c.get("geom"), c.get("sidesite")) for c in sp]
        li = tendon_lines.get(name)
        if li is None or [(t, n) for t, n, _ in items] != [(t, n) for t, n, _ in li["items"]]:
            raise ValueError(f"{assets_path}: tendon {name}: XML tree and line index differ")
        tendons[name] = {"name": name, "start": li["start"], "end": li["end"],
                         "items": [(t, n, side, line) for (t, n, side), (_, _, line) in zip(items, li["items"])]}
    actuators = []
    for g in root.find("actuator").iter("general"):
        name = g.get("name")
        cls = defaults.get(g.get("class"))

        def attr(key, g=g, cls=cls):
            v = g.get(key)
            return v if v is not None or cls is None else cls.get(key)

        actuators.append({"name": name, "line": act_lines[name], "tendon": g.get("tendon"),
                          "class": g.get("class"), "gaintype": attr("gaintype"), "dyntype": attr("dyntype"),
                          "gainprm": attr("gainprm"), "biasprm": attr("biasprm"), "dynprm": attr("dynprm"),
                          "lengthrange": attr("lengthrange"), "gainprm_from_class": g.get("gainprm") is None})
    return {"tendons": tendons, "actuators": actuators}


def source_muscles(shared: Path) -> dict:
    """The IL / LTpT / LTpL / MF muscles of MyoTorso with their sites and MuJoCo parameters (raw)."""
    mdir = shared / MYO_REL
    chain_path, assets_path = mdir / CHAIN, mdir / ASSETS
    for p in (chain_path, assets_path):
        if not p.is_file():
            raise FileNotFoundError(f"MyoTorso source file missing: {p}")
    sites = load_sites(chain_path)
    parsed = load_muscles(assets_path)
    muscles = []
    for a in parsed["actuators"]:
        m = MUSCLE_RE.match(a["name"] or "")
        if not m:
            continue
        where = f"{assets_path} l. {a['line']} (actuator {a['name']})"
        if a["gaintype"] != "muscle" or a["dyntype"] != "muscle":
            raise ValueError(f"{where}: expected gaintype/dyntype muscle, got {a['gaintype']}/{a['dyntype']}")
        tendon = parsed["tendons"].get(a["tendon"])
        if tendon is None:
            raise ValueError(f"{where}: tendon {a['tendon']!r} not in {assets_path}")
        gp = _floats(a["gainprm"], f"{where} gainprm", 9)
        lr = _floats(a["lengthrange"], f"{where} lengthrange", 2)
        dyn = _floats(a["dynprm"], f"{where} dynprm", 2)
        if gp[2] <= 0:
            raise NotImplementedError(f"{where}: gainprm force = {gp[2]:g} (MuJoCo would derive F0 from scale / "
                                      "acc0); only explicit forces are supported")
        if not (lr[1] > lr[0] and gp[1] > gp[0]):
            raise ValueError(f"{where}: empty lengthrange {lr} or range {gp[:2]}")
        path, wraps = [], []
        for tag, name, side, line in tendon["items"]:
            if tag == "site":
                if name not in sites:
                    raise ValueError(f"{assets_path} l. {line}: site {name!r} of {tendon['name']} not in {chain_path}")
                path.append({**sites[name], "name": name, "tendon_line": line})
            else:
                wraps.append({"geom": name, "sidesite": side, "line": line})
        L0 = (lr[1] - lr[0]) / (gp[1] - gp[0])
        src_len = path_length(np.array([p["mj"] for p in path]))
        muscles.append({
            "name": a["name"], "prefix": m.group(1), "level": m.group(2),
            "side": "right" if m.group(3) == "r" else "left",
            "base": a["name"][:-2], "group": GROUP[m.group(1)], "actuator": a, "tendon": tendon, "path": path,
            "wraps": wraps, "force": float(gp[2]), "scale": float(gp[3]), "range": gp[:2].tolist(),
            "lengthrange": lr[:2].tolist(), "curve": {"lmin": float(gp[4]), "lmax": float(gp[5]), "vmax": float(gp[6]),
                                                      "fpmax": float(gp[7]), "fvmax": float(gp[8])},
            "dynprm": dyn[:2].tolist(), "L0_mj": float(L0), "LT_mj": float(lr[0] - gp[0] * L0),
            "length_src": src_len, "lnorm_src": float(gp[0] + (src_len - lr[0]) / L0),
            "in_lengthrange": bool(lr[0] <= src_len <= lr[1]),
        })
    if not muscles:
        raise ValueError(f"{assets_path}: no IL_/LTpT_/LTpL_/MF_ muscle actuators found")
    return {"muscles": muscles, "n_actuators": len(parsed["actuators"]), "sites": sites}


# ----------------------------------------------------------------------------------------------
# Derivation
# ----------------------------------------------------------------------------------------------
def vertebra_centres(geo: dict) -> dict:
    """Vertebral body centre of T1-T12, L1-L5 (midpoint of the end-plate centres; T1 from landmarks.csv
    through derivation.geometry) and of the sacrum (``endplate_superior_below_L5``), our frame."""
    lm = {(b, n): np.asarray(p, dtype=float) for b, n, p, _ in list(geo["hyoid"]["landmarks"]) + list(geo["landmarks"])}
    out = {lev: 0.5 * (lm[(lev, "endplate_superior_centre")] + lm[(lev, "endplate_inferior_centre")])
           for lev in THORACIC + [f"L{i}" for i in range(1, 6)]}
    out["sacrum"] = lm[("sacrum", "endplate_superior_below_L5")]
    return out


def named_level(name: str) -> tuple[str, str] | None:
    """(body, reason) of the level named in the muscle name, or None."""
    m = NAMED_LEVEL_RE.match(name)
    if not m:
        return None
    n = int(m.group(2))
    if not 1 <= n <= 12:
        raise ValueError(f"{name}: named level {m.group(1)}{n} outside T1-T12 / ribs 1-12")
    if m.group(1) == "R":
        return f"T{n}", f"rib {n} named in the muscle name, rides on T{n}"
    return f"T{n}", f"T{n} (transverse process) named in the muscle name"


def assign_bodies(m: dict, centres: dict) -> None:
    """Set p['body'], p['rule'], p['rule_text'] for the (symmetrised) points of a muscle."""
    n = len(m["path"])
    thor = np.array([centres[t] for t in THORACIC])
    for i, p in enumerate(m["path"]):
        d = np.linalg.norm(thor - p["xyz"], axis=1)
        p["nearest"], p["nearest_m"] = THORACIC[int(np.argmin(d))], float(d.min())
        if p["body"] != TORSO:
            if p["body"] not in BODY_OF:
                raise ValueError(f"{CHAIN_NAME} l. {p['line']}: site {p['name']} on MJCF body {p['body']} has no "
                                 "spine_model body")
            p["ours"], p["rule"] = BODY_OF[p["body"]], "mjcf_body"
            p["rule_text"] = f"MJCF body {p['body']} = our {p['ours']}"
            continue
        named = named_level(m["name"]) if i in (0, n - 1) else None
        if named is not None:
            p["ours"], p["rule"] = named[0], "named_level"
            p["rule_text"] = (f"torso end point -> {named[0]}: {named[1]} (nearest vertebral body centre "
                              f"{p['nearest']}, {p['nearest_m'] * 1e3:.1f} mm)")
        else:
            p["ours"], p["rule"] = p["nearest"], "nearest"
            p["rule_text"] = (f"torso {'end' if i in (0, n - 1) else 'via'} point -> {p['nearest']}: nearest "
                              f"thoracic vertebral body centre ({p['nearest_m'] * 1e3:.1f} mm)")
        p["centre_m"] = float(np.linalg.norm(centres[p["ours"]] - p["xyz"]))


def side_physical(m: dict) -> bool:
    """Formula values of one side usable as a fibre + tendon: LT >= 0 and the resting length inside the
    lengthrange the parameters were fitted on."""
    return m["LT_mj"] >= 0.0 and m["in_lengthrange"]


def pair_parameters(r: dict, l: dict, s: float, rest_length: float) -> dict:
    """Symmetrised F0, L0, LT [N, m, ours] of a left/right pair and the rule used (see module doc)."""
    F0 = 0.5 * (r["force"] + l["force"])
    ratio = lambda a, b: max(a, b) / min(a, b) if min(a, b) > 0 else np.inf  # noqa: E731
    agree_L0 = ratio(r["L0_mj"], l["L0_mj"])
    agree_Lopt = ratio(r["L0_mj"] + r["LT_mj"], l["L0_mj"] + l["LT_mj"])
    phys = (side_physical(r), side_physical(l))
    out = {"F0": F0, "agreement_L0": agree_L0, "agreement_L0_plus_LT": agree_Lopt, "physical": phys}
    if all(phys) and agree_L0 <= PARAM_AGREEMENT and agree_Lopt <= PARAM_AGREEMENT:
        out.update(cls="source", L0=s * 0.5 * (r["L0_mj"] + l["L0_mj"]), LT=s * 0.5 * (r["LT_mj"] + l["LT_mj"]),
                   why="both sides physical (LT >= 0, resting length inside lengthrange) and agreeing within "
                       f"x{PARAM_AGREEMENT:g}")
        return out
    reasons = []
    for tag, m in (("r", r), ("l", l)):
        bad = []
        if m["LT_mj"] < 0:
            bad.append(f"LT {m['LT_mj']:.4f} m < 0")
        if not m["in_lengthrange"]:
            bad.append(f"resting length {m['length_src']:.4f} m outside lengthrange "
                       f"[{m['lengthrange'][0]:g}, {m['lengthrange'][1]:g}]")
        if bad:
            reasons.append(f"{tag}: " + ", ".join(bad))
    if all(phys):
        reasons.append(f"r/l disagree (L0 x{agree_L0:.2f}, L0+LT x{agree_Lopt:.2f})")
    ln_sides = [m["lnorm_src"] for m in (r, l) if m["in_lengthrange"]]
    lnorm = float(np.mean(ln_sides)) if ln_sides else 1.0
    out.update(cls="fallback", L0=rest_length / lnorm, LT=0.0, lnorm0=lnorm, n_lnorm_sides=len(ln_sides),
               why="; ".join(reasons))
    return out


def derive(shared: Path) -> dict:
    """Whole derivation: rows of the two tables plus diagnostics."""
    geo = tlg.derive(shared)  # registration, registered meshes and landmarks of the thoracolumbar tables
    reg = geo["diag"]["registration"]
    s, R, t = reg["scale"], reg["R"], reg["t"]

    def to_ours(p):
        return s * np.asarray(p, dtype=float) @ R.T + t

    src = source_muscles(shared)
    centres = vertebra_centres(geo)
    muscles = src["muscles"]
    for m in muscles:
        for p in m["path"]:
            p["xyz_raw"] = to_ours(p["mj"])

    # --- left/right pairs: check, repair sign errors, mirror-average ----------------------------------
    by_name = {m["name"]: m for m in muscles}
    pair_asym, sign_errors = {}, []
    for m in muscles:
        m["mirror_of"] = m["base"] + ("_l" if m["side"] == "right" else "_r")
        if m["mirror_of"] not in by_name:
            raise ValueError(f"{ASSETS_NAME}: {m['name']} has no mirror muscle {m['mirror_of']}")
    for r in muscles:
        if r["side"] != "right":
            continue
        l = by_name[r["mirror_of"]]
        if [p["body"] for p in r["path"]] != [p["body"] for p in l["path"]]:
            raise ValueError(f"{ASSETS_NAME}: {r['name']} / {l['name']}: MJCF bodies of the path sites differ")
        dists = []
        for pr, pl in zip(r["path"], l["path"]):
            a, b = pr["xyz_raw"], pl["xyz_raw"]
            d_mirror, d_copy = float(np.linalg.norm(a - MIRROR @ b)), float(np.linalg.norm(a - b))
            if d_copy < d_mirror and abs(a[1]) > SIGN_ERROR_MIN_Y:
                sign_errors.append({"muscle": l["name"], "site": pl["name"], "line": pl["line"],
                                    "partner_site": pr["name"], "partner_line": pr["line"],
                                    "y_m": round(float(b[1]), 6), "partner_y_m": round(float(a[1]), 6),
                                    "mirror_distance_m": round(d_mirror, 6)})
                pl["sign_error"] = True
                mean = a
            else:
                dists.append(d_mirror)
                mean = 0.5 * (a + MIRROR @ b)
            pr["xyz"], pl["xyz"] = mean, MIRROR @ mean
            pr["partner"], pl["partner"] = pl["name"], pr["name"]
        k = int(np.argmax(dists)) if dists else 0
        pair_asym[r["base"]] = {"max_m": float(max(dists)) if dists else 0.0, "point_index": k}
    for m in muscles:
        ymean = float(np.mean([p["xyz"][1] for p in m["path"]]))
        if (ymean > 0) != (m["side"] == "left"):
            raise ValueError(f"{m['name']}: side {m['side']} but mean y = {ymean:.4f} m")

    # --- bodies (right muscle decides, left copies: the centres lie at y = 0) ------------------------
    for m in muscles:
        if m["side"] == "right":
            assign_bodies(m, centres)
    for m in muscles:
        if m["side"] == "left":
            r = by_name[m["mirror_of"]]
            assign_bodies(m, centres)
            if [p["ours"] for p in m["path"]] != [p["ours"] for p in r["path"]]:
                raise ValueError(f"{m['name']}: body assignment differs from {r['name']}")

    # --- parameters, inclusion and resting state ---------------------------------------------------
    param_asym = {}
    for r in muscles:
        if r["side"] != "right":
            continue
        l = by_name[r["mirror_of"]]
        rest = path_length(np.array([p["xyz"] for p in r["path"]]))
        pp = pair_parameters(r, l, s, rest)
        r["params"] = l["params"] = pp
        param_asym[r["base"]] = {"force_rel": abs(r["force"] - l["force"]) / pp["F0"],
                                 "L0_ratio": pp["agreement_L0"], "L0_plus_LT_ratio": pp["agreement_L0_plus_LT"]}
    for m in muscles:
        pp = m["params"]
        params = MuscleParameters(pp["F0"], pp["L0"], pp["LT"], 0.0)
        bodies = [p["ours"] for p in m["path"]]
        reasons = []
        if len(bodies) < 2:
            reasons.append(f"only {len(bodies)} site(s)")
        if len(set(bodies)) < 2:
            reasons.append(f"all path points on {bodies[0]} after the body assignment: no force between bodies")
        if not (params.max_isometric_force > 0 and params.optimal_fibre_length > 0 and params.tendon_slack_length >= 0):
            reasons.append("non-physical parameters")
        m["included"] = not reasons
        pts = np.array([p["xyz"] for p in m["path"]])
        L = path_length(pts) if len(pts) >= 2 else float("nan")
        lm, _, alpha = rigid_tendon_fibre_kinematics(L, 0.0, params)
        m["rest"] = {"mtu_length": L, "slack": bool(L <= params.tendon_slack_length), "fibre_length": float(lm),
                     "normalised_fibre_length": float(lm) / params.optimal_fibre_length, "pennation": float(alpha),
                     "passive_force": float(muscle_force(L, 0.0, 0.0, params))}
        m["note"] = muscle_note(m, reasons)

    # --- checks against the source frame and the bones -----------------------------------------------
    meshes = {lev: geo["meshes"][lev][0] for lev in geo["meshes"]}
    thorax = to_ours(geo["myo"]["geoms"]["thorax.stl"]["points"])
    relative, bone = 0.0, {}
    for m in muscles:
        for p in m["path"]:
            lev = p["ours"]
            if lev == "T1" or lev not in meshes:
                continue
            mj_mesh = geo["myo"]["geoms"][tlg.MESH_OF[lev]]["points"]
            # offset from the vertebra's mesh centroid: ours vs s R (offset in the MJCF world)
            d = (p["xyz_raw"] - meshes[lev].mean(0)) - s * R @ (p["mj"] - mj_mesh.mean(0))
            relative = max(relative, float(np.linalg.norm(d)))
        for i in (0, len(m["path"]) - 1):  # attachments (ends): distance to the bone of their body
            p = m["path"][i]
            cloud = meshes.get(p["ours"], geo["meshes"]["T1"][0])
            dist = float(np.linalg.norm(cloud - p["xyz"], axis=1).min())
            if p["body"] == TORSO:
                dist = min(dist, float(np.linalg.norm(thorax - p["xyz"], axis=1).min()))
            if dist > bone.get(m["group"], {"max_m": -1.0})["max_m"]:
                bone[m["group"]] = {"max_m": dist, "muscle": m["name"], "point_index": i, "body": p["ours"]}
    return {"geometry": geo, "source": src, "muscles": muscles, "pair_asymmetry": pair_asym,
            "source_diagnostics": source_diagnostics(muscles, by_name),
            "param_asymmetry": param_asym, "sign_errors": sign_errors, "centres": centres,
            "registration": {"scale": s, "R": R, "t": t},
            "checks": {"site_offset_vs_mjcf_max_m": relative, "end_point_to_bone_vertex_max_m": bone}}


def source_diagnostics(muscles: list, by_name: dict) -> dict:
    """What the formula values look like (numbers quoted in the provenance ``parameters.finding``)."""
    right = [m for m in muscles if m["side"] == "right"]
    lr = {m["base"]: float(np.abs(np.subtract(m["lengthrange"], by_name[m["mirror_of"]]["lengthrange"])).max())
          for m in right}
    rest = {m["base"]: abs(m["length_src"] - by_name[m["mirror_of"]]["length_src"]) for m in right}
    ratio = {m["base"]: m["params"]["agreement_L0"] for m in right}
    lt_min = min(muscles, key=lambda m: m["LT_mj"])
    frac = {}
    for m in right:
        if m["params"]["cls"] == "source":
            frac.setdefault(m["group"], {})[m["base"]] = round(m["params"]["LT"] / m["rest"]["mtu_length"], 3)
    return {
        "n_sides_LT_negative": sum(m["LT_mj"] < 0 for m in muscles),
        "n_sides_rest_outside_lengthrange": sum(not m["in_lengthrange"] for m in muscles),
        "sides_rest_outside_lengthrange": [m["name"] for m in muscles if not m["in_lengthrange"]],
        "most_negative_LT": {"muscle": lt_min["name"], "LT_m": round(lt_min["LT_mj"], 4), "L0_m": round(lt_min["L0_mj"], 4)},
        "largest_left_right_L0_ratio": {"pair": max(ratio, key=ratio.get), "ratio": round(max(ratio.values()), 2)},
        "largest_left_right_lengthrange_difference_m": {"pair": max(lr, key=lr.get), "value": round(max(lr.values()), 6)},
        "largest_left_right_rest_length_difference_m": {"pair": max(rest, key=rest.get),
                                                        "value": round(max(rest.values()), 6)},
        "tendon_fraction_LT_over_rest_mtu_of_source_class_pairs": frac,
    }


def muscle_note(m: dict, reasons: list) -> str:
    """One-line note: exclusion, parameter class, torso points, wraps ignored, source corrections."""
    parts = []
    if reasons:
        parts.append("EXCLUDED: " + "; ".join(reasons))
    pp = m["params"]
    if pp["cls"] == "source":
        parts.append("parameters: MuJoCo normalisation, pair mean, lengths x1/0.87")
    else:
        src = (f"source resting l~ {pp['lnorm0']:.4f}" if pp["n_lnorm_sides"] else
               "l~ = 1 assumed (no side's resting length inside its lengthrange)")
        parts.append(f"parameters: ASSUMPTION fallback (formula values unusable: {pp['why']}): tendon 0, fibre = "
                     f"rest MTU / l~, {src}")
    torso = [(i, p) for i, p in enumerate(m["path"]) if p["body"] == TORSO]
    if torso:
        parts.append("torso points: " + ", ".join(
            f"{i}->{p['ours']} ({'named' if p['rule'] == 'named_level' else 'nearest'})" for i, p in torso))
    if m["wraps"]:
        parts.append("wrap geoms ignored: " + ", ".join(dict.fromkeys(w["geom"] for w in m["wraps"])))
    bad = [i for i, p in enumerate(m["path"]) if p.get("sign_error")]
    if bad:
        parts.append(f"source sign error: left site(s) at point(s) {bad} lie on the right side; replaced by the "
                     "mirrored right points")
    if m["rest"]["slack"]:
        parts.append("tendon slack at the default pose: no passive force at rest")
    return "; ".join(parts)


# ----------------------------------------------------------------------------------------------
# Output
# ----------------------------------------------------------------------------------------------
def _fmt(v: float, nd: int) -> str:
    return dm._fmt(v, nd)


def muscle_rows(res: dict) -> list:
    rows = []
    for m in res["muscles"]:
        a, tnd, pp, r = m["actuator"], m["tendon"], m["params"], m["rest"]
        src = (f"{ASSETS_NAME} lines {tnd['start']}-{tnd['end']} (spatial {tnd['name']}), l. {a['line']} (general "
               f"{m['name']}: gainprm range {m['range'][0]:g} {m['range'][1]:g}, force {m['force']:g}; lengthrange "
               f"{m['lengthrange'][0]:g} {m['lengthrange'][1]:g}); pair mean with {m['mirror_of']}")
        rows.append([m["name"], m["group"], m["side"], _fmt(pp["F0"], FORCE_DECIMALS), _fmt(pp["L0"], LENGTH_DECIMALS),
                     _fmt(pp["LT"], LENGTH_DECIMALS), "0.0", len(m["path"]), "true" if m["included"] else "false",
                     m["note"], src, "", m["mirror_of"], _fmt(r["mtu_length"], 7), _fmt(r["fibre_length"], 7),
                     _fmt(r["normalised_fibre_length"], 6), _fmt(r["pennation"], 6), _fmt(r["passive_force"], 6)])
    return rows


def path_rows(res: dict) -> list:
    rows = []
    for m in res["muscles"]:
        for i, p in enumerate(m["path"]):
            src = (f"{CHAIN_NAME} l. {p['line']}: site {p['name']} in body {p['body']} (tendon {m['tendon']['name']}, "
                   f"{ASSETS_NAME} l. {p['tendon_line']}); registered onto our T1; ")
            src += ("left site on the wrong side in the source: mirrored right point " if p.get("sign_error") else
                    "mirror-averaged with ") + f"{p['partner']}; body: {p['rule_text']}"
            rows.append([m["name"], i, p["ours"], *map(dg.fmt_length, p["xyz"]), p["body"], p["name"], "fixed", src])
    return rows


def summary(res: dict) -> dict:
    ms = res["muscles"]
    groups = sorted({m["group"] for m in ms})
    out = {"n_muscles": len(ms), "n_included": sum(m["included"] for m in ms)}
    per_group = {}
    for g in groups:
        gm = [m for m in ms if m["group"] == g]
        inc = [m for m in gm if m["included"]]
        per_group[g] = {
            "prefixes": sorted({m["prefix"] for m in gm}),
            "n_muscles": len(gm), "n_included": len(inc), "n_excluded": len(gm) - len(inc),
            "F_max_total_included_N": round(sum(m["params"]["F0"] for m in inc), 6),
            "F_max_total_source_N": round(sum(m["force"] for m in gm), 6),
            "n_parameters_source": sum(m["params"]["cls"] == "source" for m in gm),
            "n_parameters_fallback": sum(m["params"]["cls"] == "fallback" for m in gm),
        }
    out["groups"] = per_group
    out["F_max_total_included_N"] = round(sum(m["params"]["F0"] for m in ms if m["included"]), 6)
    out["F_max_total_source_N"] = round(sum(m["force"] for m in ms), 6)
    out["excluded"] = {m["name"]: m["note"] for m in ms if not m["included"]}
    rules = {}
    for m in ms:
        for p in m["path"]:
            rules[p["rule"]] = rules.get(p["rule"], 0) + 1
    out["n_path_points"] = sum(len(m["path"]) for m in ms)
    out["body_rule_counts"] = rules
    out["named_level_differs_from_nearest"] = {
        f"{m['name']}[{i}]": f"{p['ours']} (nearest {p['nearest']})" for m in ms if m["side"] == "right"
        for i, p in enumerate(m["path"]) if p["rule"] == "named_level" and p["ours"] != p["nearest"]}
    ln = {m["name"]: m["rest"]["normalised_fibre_length"] for m in ms if m["included"]}
    out["normalised_fibre_length_rest_min"] = round(min(ln.values()), 6)
    out["normalised_fibre_length_rest_min_muscle"] = min(ln, key=ln.get)
    out["normalised_fibre_length_rest_max"] = round(max(ln.values()), 6)
    out["normalised_fibre_length_rest_max_muscle"] = max(ln, key=ln.get)
    out["n_normalised_fibre_length_rest_outside_0.8_1.2"] = sum(not 0.8 <= v <= 1.2 for v in ln.values())
    out["total_passive_force_rest_N"] = round(sum(m["rest"]["passive_force"] for m in ms if m["included"]), 6)
    out["slack_tendon_at_rest"] = [m["name"] for m in ms if m["included"] and m["rest"]["slack"]]
    worst = max(res["pair_asymmetry"].items(), key=lambda kv: kv[1]["max_m"])
    out["worst_left_right_point_asymmetry_m"] = round(worst[1]["max_m"], 7) + 0.0
    out["worst_left_right_point_asymmetry_pair"] = worst[0]
    out["worst_left_right_point_asymmetry_point_index"] = worst[1]["point_index"]
    fa = max(res["param_asymmetry"].items(), key=lambda kv: kv[1]["force_rel"])
    out["worst_left_right_force_asymmetry_relative"] = round(fa[1]["force_rel"], 6)
    out["worst_left_right_force_asymmetry_pair"] = fa[0]
    la = max(res["param_asymmetry"].items(), key=lambda kv: kv[1]["L0_ratio"])
    out["worst_left_right_L0_formula_ratio"] = round(la[1]["L0_ratio"], 4)
    out["worst_left_right_L0_formula_ratio_pair"] = la[0]
    out["n_source_sign_errors_repaired"] = len(res["sign_errors"])
    return out


def parameter_table(res: dict) -> dict:
    """Per pair: the raw source values of both sides, the formula values and the rule used."""
    out = {}
    for m in res["muscles"]:
        if m["side"] != "right":
            continue
        l = next(x for x in res["muscles"] if x["name"] == m["mirror_of"])
        pp = m["params"]
        rec = {"class": pp["cls"], "why": pp["why"]}
        for tag, x in (("r", m), ("l", l)):
            rec[tag] = {"line": x["actuator"]["line"], "force_N": x["force"], "range": x["range"],
                        "lengthrange_m": x["lengthrange"], "L0_formula_m": round(x["L0_mj"], 6),
                        "LT_formula_m": round(x["LT_mj"], 6), "rest_length_source_m": round(x["length_src"], 6),
                        "rest_lnorm_source": round(x["lnorm_src"], 4), "rest_inside_lengthrange": x["in_lengthrange"]}
        rec["ours"] = {"F0_N": round(pp["F0"], 6), "L0_m": round(pp["L0"], 7), "LT_m": round(pp["LT"], 7),
                       "rest_lnorm": round(m["rest"]["normalised_fibre_length"], 4)}
        out[m["base"]] = rec
    return out


def provenance(res: dict, shared: Path) -> dict:
    mdir = shared / MYO_REL
    hdir = shared / dg.HYOID_REL
    files = [mdir / "README.md", mdir / "LICENSE", mdir / CHAIN, mdir / ASSETS, mdir / "meshes" / "thoracic1_s.stl",
             mdir / "meshes" / "thorax.stl", hdir / dg.OSIM_NAME, hdir / "Geometry" / "tlspine.vtp"]
    reg = res["registration"]
    s = summary(res)
    sd = res["source_diagnostics"]
    ms = res["muscles"]
    curve = {k: sorted({m["curve"][k] for m in ms}) for k in ("lmin", "lmax", "vmax", "fvmax")}
    fp = [m["curve"]["fpmax"] for m in ms]
    dyn = sorted({tuple(m["dynprm"]) for m in ms})
    wraps = {}
    for m in ms:
        for w in m["wraps"]:
            wraps.setdefault(w["geom"], []).append(m["name"])
    torso_points = {m["name"]: [f"{i} {p['name']} -> {p['ours']} ({p['rule']})" for i, p in enumerate(m["path"])
                                if p["body"] == TORSO] for m in ms if m["side"] == "right" and
                    any(p["body"] == TORSO for p in m["path"])}
    return {
        "description": "Thoracolumbar erector spinae (iliocostalis IL_*, longissimus LTpT_* / LTpL_*) and multifidus "
                       "(MF_*) of spine_model: parameters, paths at the default pose and resting state, derived from "
                       "the MyoTorso MJCF model (MyoBack, converted from Christophy et al. 2012).",
        "generated_by": "derivation/thoracolumbar_muscles.py (deterministic; imports "
                        "derivation/thoracolumbar_geometry.py and derivation/muscles.py)",
        "outputs": [f"spine_model/model/data/{o}" for o in OUTPUTS],
        "source": {
            "model": "MyoTorso (MuJoCo MJCF): torso/assets/myotorso_chain.xml (bodies, sites) and "
                     "torso/assets/myotorso_assets.xml (spatial tendons, general muscle actuators)",
            "citation": "Walia R et al. (2025) MyoBack: a musculoskeletal model of the human back with integrated "
                        "exoskeleton, bioRxiv doi:10.1101/2025.03.13.643057; converted from Christophy M, Faruk Senan "
                        "NA, Lotz JC, O'Reilly OM (2012) Biomech Model Mechanobiol 11:19-34 (Lumbar_C_210)",
            "repository": "MyoHub/myo_sim, folder torso/",
            "commit": dg.source_commit(mdir / "README.md"), "licence": "Apache-2.0 (LICENSE, XML headers)",
            "files": [{"path": str(f.relative_to(shared)), "sha1": dg.sha1_file(f)} for f in files],
            "note": "the HYOID .osim / tlspine.vtp and the MyoTorso meshes are read only through "
                    "derivation/thoracolumbar_geometry.py (registration onto our T1, vertebral body centres, bone distance "
                    "check)",
            "scope": f"{len(ms)} of the {res['source']['n_actuators']} actuators (prefixes IL_, LTpT_, LTpL_, MF_); "
                     "psoas, quadratus lumborum, obliques and rectus abdominis are not part of this set",
            "christophy_original_values": "not available: the Christophy 2012 .osim in shared/ "
                                          "(kinematicPassengerModel_Christophy2012_Mortensen) is skeleton-only; no "
                                          "file in shared/ states the original optimal fibre / tendon slack lengths",
        },
        "columns": {
            "thoracolumbar_muscles.csv": {
                "name": "MJCF actuator name (verbatim; suffix _r right, _l left)",
                "group": "iliocostalis (IL_), longissimus (LTpT_ pars thoracis, LTpL_ pars lumborum), multifidus (MF_)",
                "side": "right (_r, y < 0) / left (_l, y > 0); checked",
                "max_isometric_force_N": "pair mean of gainprm[2] (force) [N], not scaled",
                "optimal_fibre_length_m": "see parameters: class source = pair mean of (LR1 - LR0)/(range1 - range0) x s; "
                                          "class fallback = mtu_length_rest / l~0 [m]",
                "tendon_slack_length_m": "rigid tendon length; class source = pair mean of LR0 - range0 L0 x s; class "
                                         "fallback = 0 [m]",
                "pennation_at_optimal_rad": "0 (MuJoCo muscles have no pennation)",
                "n_points": "sites of the spatial tendon (wrap geoms not counted)",
                "included": "true / false (see note)",
                "note": "exclusion reason, parameter class (and why), thoracic body of the torso points, wrap geoms "
                        "ignored, source corrections",
                "source": f"{ASSETS_NAME} lines of the spatial tendon and of the general actuator with the raw values",
                "function_groups": "empty: the MJCF has no functional groups",
                "mirror_of": "the left/right partner",
                "mtu_length_rest_m": "path length at the default pose [m]",
                "fibre_length_rest_m": "rigid-tendon fibre length (spine_model.laws.muscle.rigid_tendon_fibre_kinematics) [m]",
                "normalised_fibre_length_rest": "fibre_length_rest_m / optimal_fibre_length_m [-]",
                "pennation_rest_rad": "0",
                "passive_force_rest_N": "passive force at rest, activation 0 (spine_model.laws.muscle.muscle_force) [N]",
            },
            "thoracolumbar_muscle_paths.csv": {
                "muscle": "muscle name", "point_index": "0-based order of the sites in the spatial tendon",
                "body": "spine_model body carrying the point (T1-T12, L1-L5, sacrum; see body_assignment)",
                "x_m, y_m, z_m": "global position in our frame at t = 0 (default pose) [m]",
                "osim_body": "MJCF body of the site", "osim_point_name": "MJCF site name",
                "kind": "fixed (every MJCF site is fixed in its body)",
                "source": f"{CHAIN_NAME} line of the site, {ASSETS_NAME} line of its reference in the tendon, "
                          "symmetrisation, body rule",
            },
        },
        "frame": {
            "method": "sites composed down the MJCF chain from sacrum (derivation.thoracolumbar_geometry.element_frame, "
                      "pos + quat / euler in rad), then p_ours = s R p + t: the registration of MyoTorso's "
                      "thoracic1_s.stl onto our T1 (thoracolumbar_provenance.yaml, registration), i.e. exactly the "
                      "transform of the vertebra meshes, CGs and landmarks of thoracolumbar_bodies/landmarks.csv",
            "scale": dg._r(reg["scale"], 9), "rotation_matrix": dg._r(np.asarray(reg["R"]).tolist(), 9),
            "translation_m": dg._r(np.asarray(reg["t"]).tolist(), 9),
            "site_offset_from_vertebra_vs_mjcf_max_m": dg._r(res["checks"]["site_offset_vs_mjcf_max_m"], 3),
            "site_offset_check": "for every point on T2-T12, L1-L5 or the sacrum: (point - registered mesh centroid) "
                                 "minus s R (MJCF site - MJCF mesh centroid); zero up to round-off, i.e. every site "
                                 "keeps its place relative to its vertebra, scaled by s",
            "composition_check": "one-off (not needed to rerun): MuJoCo 4.0.1 mj_forward of the chain (head include and "
                                 "scene removed, compiler angle=radian) gives site_xpos within 1e-15 m of this "
                                 "script's composition for all 420 sites of these muscles",
            "end_point_to_bone_max": {g: {**v, "max_m": round(v["max_m"], 4)}
                                      for g, v in res["checks"]["end_point_to_bone_vertex_max_m"].items()},
            "end_point_to_bone_note": "largest distance of a path end point to the nearest vertex of its body's "
                                      "registered bone mesh (torso points: vertebra or MyoTorso thorax.stl rib cage). "
                                      "The largest values are sacrum origins on the ilium / posterior iliac crest, "
                                      "which the sacrum mesh does not contain, and rib-angle insertions (coarse rib "
                                      "cage mesh)",
        },
        "body_assignment": {
            "sacrum_lumbar": "MJCF sacrum -> sacrum (pelvis lumped, as in thoracolumbar_bodies.csv), lumbarN -> LN",
            "torso": "MyoTorso's torso is one rigid body (T1-T12 + rib cage); ours has T1 ... T12 (rib cage lumped "
                     "into the vertebrae). Rule per torso point: (1) the path END point of a muscle whose name "
                     "names a level goes to that level: IL_Rn / LTpT_Rn insert on rib n, and a rib rides on the "
                     "vertebra of the same number (ASSUMPTION: rib n articulates with Tn's transverse process and "
                     "with the body of Tn, for ribs 2-9 also with that of T(n-1); it is lumped into Tn), "
                     "LTpT_Tn inserts on the transverse "
                     "process of Tn; (2) every other torso point (the via points that lead the path over the back "
                     "of the rib cage) goes to the thoracic vertebra with the nearest vertebral body centre "
                     "(midpoint of its superior and inferior end-plate centres). Applied to the right muscle and "
                     "copied to its mirror (the centres lie at y = 0)",
            "rule_counts": dict(s["body_rule_counts"]),
            "named_level_differs_from_nearest": dict(s["named_level_differs_from_nearest"]),
            "torso_points_right_muscles": torso_points,
            "via_points": "consecutive points on the same body are kept (their segment is internal, constant length); "
                          "via points on intermediate thoracic vertebrae load those vertebrae (spine_model.laws.muscle_paths)",
            "excluded_rule": "a muscle with all points on one body after the assignment is excluded (none here)",
        },
        "wrapping": {
            "treatment": "wrap geoms of the spatial tendons ignored, their sites kept: straight segments between sites "
                         "(as derivation/muscles.py for OpenSim paths); side sites are not path points",
            "wrap_geoms": {g: {"n_muscles": len(v), "muscles": v} for g, v in wraps.items()},
            "default_pose_effect": "one-off (not needed to rerun): MuJoCo 4.0.1 actuator_length at qpos0 minus the "
                                   "straight site path: 0.95-1.19 mm for LTpT_T1-T3 (Chest_r/l_ellipsoid, a sphere), "
                                   "0.33 mm LTpT_T4, 0.18 mm IL_L2, <= 0.01 mm for the others (wrapping inactive or "
                                   "tangent at rest). In large motions the straight path may cut through the rib cage / back "
                                   "surfaces where MyoTorso's wraps would deflect it (not modelled)",
        },
        "parameters": {
            "mujoco_muscle": "gainprm = [range0, range1, force, scale, lmin, lmax, vmax, fpmax, fvmax]; MuJoCo "
                             "normalises the actuator (tendon) length L as l~ = range0 + (L - LR0) / L0 with "
                             "lengthrange [LR0, LR1] and L0 = (LR1 - LR0) / (range1 - range0), i.e. a rigid-tendon "
                             "MTU with optimal fibre length L0 and tendon length LT = LR0 - range0 L0 (l~ = (L - LT) / "
                             "L0). F0 = force when force > 0 (all 126 here; the class default force -1 / scale 200 "
                             "is overridden by every actuator, so F0 = scale / acc0 is never used)",
            "scaling": "lengths (path, L0, LT) x s = 1/0.87 (the registration scale): every MyoTorso vertebra mesh is a "
                       "HYOID tlspine shell scaled by 0.87 (thoracolumbar_provenance.yaml), so scaling all lengths together keeps every pose's normalised fibre length "
                       "(and the force-length state) as in the source. F0 is not scaled (a geometrically similar "
                       f"muscle would have F0 x s^2 = {reg['scale'] ** 2:.3f}; not applied, as the masses of "
                       "thoracolumbar_bodies.csv are not scaled)",
            "finding": f"the formula values are mostly NOT physical fibre / tendon lengths (the "
                       "conversion appears to have fitted range, F0 and fpmax per muscle and side, MyoConverter-style; "
                       f"the source does not document it): {sd['n_sides_LT_negative']} of {len(ms)} sides give "
                       f"LT < 0 (down to {sd['most_negative_LT']['LT_m']} m, {sd['most_negative_LT']['muscle']} with "
                       f"L0 = {sd['most_negative_LT']['L0_m']} m), left and right L0 differ up to "
                       f"x{sd['largest_left_right_L0_ratio']['ratio']} ({sd['largest_left_right_L0_ratio']['pair']}) "
                       "although the site geometry is symmetric (default-pose lengths of the two sides within "
                       f"{sd['largest_left_right_rest_length_difference_m']['value'] * 1e3:.2f} mm), and "
                       f"{sd['n_sides_rest_outside_lengthrange']} sides have a default-pose length outside their "
                       "lengthrange (e.g. LTpT_T1, whose lumbar1-torso attachment is rigid in MyoTorso)",
            "source_diagnostics": sd,
            "rule": f"per pair: class 'source' if both sides have LT >= 0 and their default-pose length inside the "
                    f"lengthrange, and L0 and L0 + LT agree within x{PARAM_AGREEMENT:g}: L0, LT = pair means x s. "
                    "Otherwise class 'fallback' (ASSUMPTION): LT = 0 (all-fibre MTU) and L0 = rest MTU length / "
                    "l~0, l~0 = the source's default-pose normalised length range0 + (L_rest - LR0) / L0 (pair mean "
                    "over the sides with L_rest inside the lengthrange; 1 if neither). The fallback keeps the "
                    "source's resting force-length state (the well-determined part of the fit) but not its "
                    "excursion scaling: L0 becomes the whole MTU length",
            "pennation": "0 for all (MuJoCo has no pennation)",
            "not_used": {
                "dynprm_tau_act_deact_s": [list(d) for d in dyn],
                "dynprm_note": "MuJoCo muscle activation time constants (the Millard/Thelen form of "
                               "spine_model.laws.muscle.activation_derivative); recorded only, the musculature uses its own "
                               "defaults",
                "curve_lmin_lmax_vmax_fvmax": curve,
                "fpmax_range": [min(fp), max(fp)],
                "curve_note": "MuJoCo's force-length / passive / force-velocity curves (lmin, lmax, vmax [L0/s], fpmax "
                              "= passive force at lmax / F0, fvmax) are replaced by spine_model.laws.muscle's Millard 2012 "
                              "curves (vmax 10 L0/s in both)",
            },
            "per_pair": parameter_table(res),
        },
        "symmetry": {
            "method": "each right site p_R and its left partner p_L (same index in the tendon) are replaced by m = (p_R + "
                      "M p_L)/2 and M m, M = diag(1, -1, 1); F0, L0, LT are pair means (see parameters.rule)",
            "source_sign_errors": res["sign_errors"],
            "source_sign_error_rule": f"a left site whose unmirrored position is closer to its right partner than its "
                                      f"mirror image and lies more than {SIGN_ERROR_MIN_Y * 1e3:g} mm off the mid-plane "
                                      "(the source did not negate z) is replaced by the mirrored right site",
            "worst_point_asymmetry_m": s["worst_left_right_point_asymmetry_m"],
            "worst_point_asymmetry_pair": s["worst_left_right_point_asymmetry_pair"],
            "per_pair_max_point_asymmetry_m": {k: round(v["max_m"], 7) + 0.0 for k, v in res["pair_asymmetry"].items()},
            "worst_force_asymmetry_relative": s["worst_left_right_force_asymmetry_relative"],
            "worst_force_asymmetry_pair": s["worst_left_right_force_asymmetry_pair"],
        },
        "rest_state": {
            "pose": "default pose (t = 0), activation 0, velocity 0, rigid tendon (spine_model.laws.muscle)",
            "passive_curve": "spine_model.laws.muscle FIBRE_FORCE_LENGTH_CURVE (zero at and below the optimal fibre length)",
        },
        "summary": s,
        "caveats": [
            "Fallback parameters (most muscles) are an ASSUMPTION: with LT = 0 the fibre is the whole MTU, so a "
            "given MTU stretch changes the normalised fibre length less than with a tendon (flatter force-length "
            "relation, lower passive stiffness). The source-class pairs have tendons of "
            f"{_frac_range(sd, 'longissimus')} of the rest MTU length in the longissimus and "
            f"{_frac_range(sd, 'iliocostalis')} in the iliocostalis (lumbar part), so for long-tendon fascicles "
            "the fallback fibre is likely too long.",
            "F0 is the converted (apparently fitted) MyoTorso force (left and right differ up to the worst_force_asymmetry above), not "
            "Christophy's original value (not available here).",
            "Straight segments: MyoTorso's wrap geoms (back cylinders, chest spheres) are not modelled; at the "
            "default pose they change the lengths by at most 1.2 mm.",
            "Rib attachments ride on the vertebra of the same number and via points on the nearest vertebra: the "
            "rib cage is rigid with its vertebrae (as thoracolumbar_bodies.csv lumps it).",
            "LTpT_T1 / LTpT_T2 run from L1 / L2 to T1 / T2: in MyoTorso L1-torso is rigid, so their source "
            "parameters were fitted on (almost) no excursion; in our model they span the thoracic joints.",
            "The rigid tendon and the curves are this model's (spine_model.laws.muscle), not MuJoCo's. MyoTorso's "
            "active force-length curve spans l~ = lmin 0 ... lmax 2 (wider than the Millard curve, 0.44-1.81): "
            "fibres resting far from l~ = 1 (the normalised_fibre_length_rest extremes in the summary, e.g. "
            "LTpT_R12 at 0.49) give much less active force here than in MyoTorso.",
        ],
    }


def _frac_range(sd: dict, group: str) -> str:
    v = list(sd["tendon_fraction_LT_over_rest_mtu_of_source_class_pairs"].get(group, {}).values())
    return f"{min(v):.2f}-{max(v):.2f}" if v else "(none)"


def write_outputs(res: dict, shared: Path, out: Path) -> None:
    import yaml

    out.mkdir(parents=True, exist_ok=True)
    dg._write_csv(out / OUTPUTS[0], MUSCLE_COLUMNS, muscle_rows(res))
    dg._write_csv(out / OUTPUTS[1], PATH_COLUMNS, path_rows(res))
    text = yaml.safe_dump(provenance(res, shared), sort_keys=False, allow_unicode=True, width=100)
    (out / OUTPUTS[2]).write_text(text, encoding="utf-8")


def print_summary(res: dict) -> None:
    s = summary(res)
    print(f"muscles: {s['n_muscles']}, included {s['n_included']}; path points {s['n_path_points']}, body rules "
          f"{s['body_rule_counts']}")
    for g, d in s["groups"].items():
        print(f"  {g:13s} {d['n_included']:3d}/{d['n_muscles']:3d} included, F_max {d['F_max_total_included_N']:8.2f} N "
              f"(source {d['F_max_total_source_N']:8.2f} N); parameters source {d['n_parameters_source']}, fallback "
              f"{d['n_parameters_fallback']}")
    print(f"named level != nearest: {s['named_level_differs_from_nearest']}")
    print(f"resting l~: {s['normalised_fibre_length_rest_min']:.3f} ({s['normalised_fibre_length_rest_min_muscle']}) .. "
          f"{s['normalised_fibre_length_rest_max']:.3f} ({s['normalised_fibre_length_rest_max_muscle']}); outside "
          f"0.8-1.2: {s['n_normalised_fibre_length_rest_outside_0.8_1.2']}; passive at rest "
          f"{s['total_passive_force_rest_N']:.2f} N")
    print(f"worst L/R point asymmetry {s['worst_left_right_point_asymmetry_m'] * 1e3:.3f} mm "
          f"({s['worst_left_right_point_asymmetry_pair']}, point {s['worst_left_right_point_asymmetry_point_index']}); "
          f"force {s['worst_left_right_force_asymmetry_relative'] * 100:.1f} % ({s['worst_left_right_force_asymmetry_pair']}); "
          f"sign errors repaired {s['n_source_sign_errors_repaired']}")
    print(f"checks: {res['checks']}")


def main(argv=None) -> int:
    return run(__doc__, derive, write_outputs, print_summary, argv)


if __name__ == "__main__":
    sys.exit(main())
