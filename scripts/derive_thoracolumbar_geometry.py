#!/usr/bin/env python
"""Derive thoracolumbar (T2-T12, L1-L5, sacrum) inertial data and vertebral landmarks in the spine_model frame.

Usage::

    python scripts/derive_thoracolumbar_geometry.py [--shared PATH] [--out DIR] [--figure PNG] [--quiet]

(default ``--shared <repo>/../shared``, ``--out <repo>/spine_model/data``; ``--figure`` optional, e.g.
``/tmp/whole_spine_sagittal.png``). Writes ``thoracolumbar_bodies.csv`` (columns of bodies.csv),
``thoracolumbar_landmarks.csv`` (layout of landmarks.csv) and ``thoracolumbar_provenance.yaml``.
Deterministic, same rounding as scripts/derive_geometry.py (1e-7 m, 1e-9 kg, 1e-12 kg m^2).

Sources (read-only, under ``shared/reference_sources``)
-------------------------------------------------------
* ``myo_sim_MyoTorso``: MJCF kinematic tree (``torso/assets/myotorso_chain.xml``) with the inertials of
  sacrum, lumbar5..lumbar1 and one rigid ``torso`` (T1-T12 + rib cage as visual meshes only), and the
  bone meshes (``meshes/thoracic1_s..thoracic12_s.stl``, ``lumbar1..5.stl``, ``sacrum.stl``). The body
  frames are composed down the chain (pos + quat / euler, radians) from the ``sacrum`` body, whose
  quaternion (0.707035 0.707179 0 0) turns the OpenSim y-up frame into MuJoCo's z-up world; the MuJoCo
  world then has our axes (x anterior, y left, z superior). Mesh vertices are placed with their geom
  pos/quat in the body frame.
* ``kinematicPassengerModel_Christophy2012_Mortensen/Christophy2012_axialRotationUpd_skeletonOnly.osim``:
  the same masses and inertias (checked equal); its lumbar joint frames differ from MyoTorso's and its
  meshes are not in the repository, so it is used only for that check.
* ``opensim_HYOID_Mortensen2018_neck``: our T1 (top shell of tlspine.vtp, through
  scripts/derive_geometry.py) and, as a cross-check only, the rest of tlspine.vtp (HYOID's own rigid
  thoracolumbar spine in HYOID's pose).
* ``../notes/literature.md``: Pearsall et al. 1996 (trunk mass per level 1.1 % of body mass at T1 to
  2.6 % at L5), used only for the labelled thoracic mass assumption.

Registration onto our T1
------------------------
Every MyoTorso vertebra mesh is a tlspine.vtp shell scaled by 0.87 (the same 212 vertices; checked to
about 1 um). MyoTorso's thoracic1_s is therefore mapped onto our T1 (tlspine T1 in our frame) by the
similarity transform (scale, rotation, translation; Umeyama least squares over the 212 vertex pairs,
pairs found by iterative closest points). The fitted scale is 1/0.87, i.e. the MyoTorso spine is
brought back to HYOID's size; positions (mesh vertices, CGs) are transformed with it, masses and
inertias are not scaled (they are the source values; see the provenance caveats).

Bodies
------
* L1-L5, sacrum: MyoTorso inertial mass, CG (inertial pos in the body frame) and diagonal inertia
  (rotated by the inertial quat and the body orientation into our axes); identical values in the
  Christophy .osim.
* T2-T12: no source has per-vertebra thoracic masses, CGs or inertias (MyoTorso / Christophy carry
  T1-T12 and the rib cage in one rigid 18.619 kg ``torso``). ASSUMPTIONS, labelled in every row:
  mass = (torso mass - our T1 mass) x w_i / sum(w_T2..T12) with w_i = 1.1 + 1.5 k/16 (% body mass,
  k = 0 for T1 ... 16 for L5: Pearsall 1996's end values interpolated linearly over the 17 levels);
  CG = centroid of the registered vertebra mesh + one common offset d chosen so that T1 (ours) +
  T2..T12 have the torso's CG; inertia = that of the vertebra mesh as a uniform solid scaled to the mass
  (the method used for C1-C7 and T1 in derive_geometry.py), about the CG.

Landmarks
---------
Mid-sagittal section (y = 0) of each registered mesh with the functions of derive_geometry.py: body
rims (diagonal extremes), end-plate centres (rim midpoints), posterior_wall_superior, lamina and
spinous points. Sacrum: S1 superior end plate from the largest section loop (anterior-superior max(x+z),
posterior-superior max(z-x), centre = midpoint) and ``endplate_superior_below_L5`` (foot of the
perpendicular from L5's inferior end-plate centre on that line; the coarse sacrum mesh reaches 2-3 cm
in front of L5). Facets are not derived (see provenance). Everything is then symmetrised about y = 0
(derive_geometry.symmetrise).
"""
from __future__ import annotations

import argparse
import importlib.util
import re
import struct
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np


def _load_derive_geometry():
    """Import scripts/derive_geometry.py (works whether or not scripts/ is on sys.path)."""
    path = Path(__file__).resolve().parent / "derive_geometry.py"
    spec = importlib.util.spec_from_file_location("derive_geometry", path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("derive_geometry", mod)
    spec.loader.exec_module(mod)
    return mod


dg = _load_derive_geometry()

MYO_REL = "reference_sources/myo_sim_MyoTorso"
CHAIN = "torso/assets/myotorso_chain.xml"
ASSETS = "torso/assets/myotorso_assets.xml"
CHRIS_REL = "reference_sources/kinematicPassengerModel_Christophy2012_Mortensen"
CHRIS_OSIM = "Christophy2012_axialRotationUpd_skeletonOnly.osim"
LITERATURE = "notes/literature.md"

THORACIC = [f"T{i}" for i in range(2, 13)]
LUMBAR = [f"L{i}" for i in range(1, 6)]
LEVELS = THORACIC + LUMBAR + ["sacrum"]
MESH_OF = {**{f"T{i}": f"thoracic{i}_s.stl" for i in range(1, 13)},
           **{f"L{i}": f"lumbar{i}.stl" for i in range(1, 6)}, "sacrum": "sacrum.stl"}
MYO_BODY = {**{f"L{i}": f"lumbar{i}" for i in range(1, 6)}, "sacrum": "sacrum"}
PEARSALL_T1, PEARSALL_L5 = 1.1, 2.6  # % body mass (literature.md, Pearsall et al. 1996 abstract)
SPINE_ORDER = [f"T{i}" for i in range(1, 13)] + LUMBAR  # k = 0 ... 16 of the Pearsall interpolation
REGISTRATION_TOL = 1e-5  # m, largest vertex residual accepted for the T1 similarity registration


# ----------------------------------------------------------------------------------------------
# MJCF / STL reading
# ----------------------------------------------------------------------------------------------
def quat_matrix(q) -> np.ndarray:
    """Rotation matrix of a MuJoCo quaternion (w, x, y, z); normalised first as MuJoCo does."""
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def euler_matrix(angles) -> np.ndarray:
    """MuJoCo ``euler`` with the default eulerseq "xyz" (intrinsic), angles in rad: Rx Ry Rz."""
    a = np.asarray(angles, dtype=float)
    return dg.axis_rotation([1, 0, 0], a[0]) @ dg.axis_rotation([0, 1, 0], a[1]) @ dg.axis_rotation([0, 0, 1], a[2])


def element_frame(el: ET.Element) -> np.ndarray:
    """4x4 pose of an MJCF body / geom / inertial in its parent frame (pos + quat or euler)."""
    pos = np.array(el.get("pos", "0 0 0").split(), dtype=float)
    if el.get("quat") is not None:
        R = quat_matrix(np.array(el.get("quat").split(), dtype=float))
    elif el.get("euler") is not None:
        R = euler_matrix(np.array(el.get("euler").split(), dtype=float))
    else:
        R = np.eye(3)
    return dg.homogeneous(R, pos)


def read_stl(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Binary STL -> (unique vertices (N, 3), triangles (M, 3)); facet order and winding kept."""
    raw = path.read_bytes()
    n = struct.unpack("<I", raw[80:84])[0]
    if len(raw) != 84 + 50 * n:
        raise ValueError(f"{path}: not a binary STL of {n} facets")
    rec = np.frombuffer(raw[84:], dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))
    corners = rec["v"].reshape(-1, 3).astype(float)
    pts, inv = np.unique(corners, axis=0, return_inverse=True)
    return pts, inv.reshape(-1, 3)


def mjcf_lines(path: Path, tag: str) -> list[int]:
    """1-based line numbers of the elements ``<tag`` in document order (for citations)."""
    return [i + 1 for i, line in enumerate(path.read_text(encoding="utf-8").splitlines())
            if re.search(rf"<{tag}[\s>/]", line)]


def load_myotorso(shared: Path) -> dict:
    """Body frames, inertials and mesh geoms of MyoTorso in the MuJoCo world (our axes, unregistered).

    The chain file is an include whose top body is ``sacrum``; it is composed from the identity (the
    parent body ``Torso`` of myotorso.xml only translates it, which the registration absorbs).
    """
    mdir = shared / MYO_REL
    chain_path = mdir / CHAIN
    root = ET.parse(chain_path).getroot()
    assets = ET.parse(mdir / ASSETS).getroot()
    mesh_file = {m.get("name"): Path(m.get("file")).name for m in assets.iter("mesh")}
    inertial_lines = iter(mjcf_lines(chain_path, "inertial"))
    bodies, geoms = {}, {}

    def walk(el, X, parent):
        for b in el.findall("body"):
            Xb = X @ element_frame(b)
            entry = {"X": Xb, "parent": parent}
            inert = b.find("inertial")
            if inert is not None:
                Xi = element_frame(inert)
                entry["inertial"] = {
                    "mass": float(inert.get("mass")),
                    "pos": np.array(inert.get("pos").split(), dtype=float),
                    "R": Xi[:3, :3],
                    "diag": np.array(inert.get("diaginertia").split(), dtype=float),
                    "text": ET.tostring(inert, encoding="unicode").strip(),
                    "line": next(inertial_lines),
                }
            bodies[b.get("name")] = entry
            for g in b.findall("geom"):
                if g.get("type") == "mesh":
                    f = mesh_file[g.get("mesh")]
                    Xg = Xb @ element_frame(g)
                    pts, tris = read_stl(mdir / "meshes" / f)
                    geoms[f] = {"body": b.get("name"), "X": Xg, "points": pts @ Xg[:3, :3].T + Xg[:3, 3],
                                "tris": tris, "topology": dg.check_closed(tris)}
            walk(b, Xb, b.get("name"))

    walk(root, np.eye(4), None)
    return {"bodies": bodies, "geoms": geoms}


def christophy_inertials(shared: Path) -> dict:
    """Mass, mass_center and inertia of the Christophy 2012 skeleton-only .osim bodies (OpenSim 2.x),
    with the line of ``<mass>`` for the citation."""
    path = shared / CHRIS_REL / CHRIS_OSIM
    lines = path.read_text(encoding="utf-8").splitlines()
    out, current = {}, None
    for i, line in enumerate(lines):
        m = re.search(r'<Body name="([^"]+)"', line)
        if m:
            current = m.group(1)
        if current and "<mass>" in line and current not in out:
            out[current] = {"line": i + 1}
    root = ET.parse(path).getroot()
    for b in root.iter("Body"):
        name = b.get("name")
        if name in out:
            f = {k: float(b.findtext(k)) for k in ("mass", "inertia_xx", "inertia_yy", "inertia_zz",
                                                    "inertia_xy", "inertia_xz", "inertia_yz")}
            out[name].update(mass=f["mass"], mass_center=dg._vec(b.findtext("mass_center")),
                             inertia=np.array([[f["inertia_xx"], f["inertia_xy"], f["inertia_xz"]],
                                               [f["inertia_xy"], f["inertia_yy"], f["inertia_yz"]],
                                               [f["inertia_xz"], f["inertia_yz"], f["inertia_zz"]]]))
    return out


# ----------------------------------------------------------------------------------------------
# Registration
# ----------------------------------------------------------------------------------------------
def similarity_fit(A: np.ndarray, B: np.ndarray, scale: bool = True) -> tuple[float, np.ndarray, np.ndarray]:
    """Least-squares s, R, t with s R a_i + t ~ b_i for paired points (Umeyama 1991); R proper."""
    ma, mb = A.mean(axis=0), B.mean(axis=0)
    A0, B0 = A - ma, B - mb
    U, S, Vt = np.linalg.svd(B0.T @ A0)
    D = np.eye(3)
    D[2, 2] = np.sign(np.linalg.det(U @ Vt))
    R = U @ D @ Vt
    s = float((S * np.diag(D)).sum() / (A0 ** 2).sum()) if scale else 1.0
    return s, R, mb - s * R @ ma


def match_shapes(A: np.ndarray, B: np.ndarray, start_angles_deg=(0.0,), iterations: int = 100) -> dict:
    """Pair the vertices of A with those of B (same shape up to a similarity) by iterative closest
    points with a similarity update, started from centroid + RMS-radius scale + rotations about y.
    Returns the best fit (smallest largest residual) with its pairing."""
    from scipy.spatial import cKDTree

    tree = cKDTree(B)
    s0 = float(np.sqrt(((B - B.mean(0)) ** 2).sum() / ((A - A.mean(0)) ** 2).sum()))
    best = None
    for ang in start_angles_deg:
        R = dg.axis_rotation([0, 1, 0], np.radians(ang))
        s, t = s0, B.mean(0) - s0 * R @ A.mean(0)
        idx_prev = None
        for _ in range(iterations):
            _, idx = tree.query(s * A @ R.T + t)
            s, R, t = similarity_fit(A, B[idx])
            if idx_prev is not None and np.array_equal(idx, idx_prev):
                break
            idx_prev = idx
        d, idx = tree.query(s * A @ R.T + t)
        if best is None or d.max() < best["max"]:
            best = {"s": s, "R": R, "t": t, "pairs": idx, "max": float(d.max()),
                    "rms": float(np.sqrt(np.mean(d ** 2))), "bijective": len(set(idx.tolist())) == len(A)}
    return best


def sagittal_angle_deg(R: np.ndarray) -> float:
    """Rotation angle about our y axis (left) of a near-sagittal rotation, deg (positive = flexion:
    z towards x)."""
    return float(np.degrees(np.arctan2(R[0, 2] - R[2, 0], R[0, 0] + R[2, 2])))


def off_sagittal_deg(R: np.ndarray) -> float:
    """Angle between R's image of the y axis and the y axis, deg (non-sagittal part of R)."""
    return float(np.degrees(np.arccos(np.clip(R[1, 1], -1.0, 1.0))))


# ----------------------------------------------------------------------------------------------
# Landmarks
# ----------------------------------------------------------------------------------------------
def vertebra_landmarks(points: np.ndarray, tris: np.ndarray, label: str, mesh_name: str) -> dict:
    """Landmarks of a thoracic / lumbar vertebra (methods of derive_geometry.py, see module doc)."""
    body, arch = dg.split_anterior_posterior(dg.midsagittal_loops(points, tris), label)
    lm = dg.vertebral_body_landmarks(body, is_c2=False)
    lm.update(dg.posterior_arch_landmarks(arch))
    return {k: (p, f"{mesh_name}: {meth}") for k, (p, meth) in lm.items()}


def sacrum_landmarks(points: np.ndarray, tris: np.ndarray, mesh_name: str, l5: dict) -> dict:
    """S1 superior end plate on the largest mid-sagittal loop of the sacrum mesh, with the rim rule of
    the vertebrae (anterior-superior max(x+z), posterior-superior max(z-x), centre = midpoint).

    The coarse sacrum meshes have no sacral canal at y = 0 and their top outline runs to an anterior
    tip in front of L5, so the rim midpoint lies anterior of the L5 end plate; ``endplate_superior_below_L5``
    is the foot of the perpendicular from L5's endplate_inferior_centre on the S1 end-plate line.
    """
    loops = dg.midsagittal_loops(points, tris)
    area = [abs(np.sum(L[:, 0] * np.roll(L[:, 2], -1) - np.roll(L[:, 0], -1) * L[:, 2])) / 2 for L in loops]
    body = loops[int(np.argmax(area))]
    a = dg.extreme_point(body, 1, 1)
    p = dg.extreme_point(body, -1, 1)
    c5 = l5["endplate_inferior_centre"][0]
    e = (a - p) / np.linalg.norm(a - p)
    foot = p + ((c5 - p) @ e) * e
    return {
        "body_anterior_superior": (a, f"{mesh_name}: largest mid-sagittal section loop: vertex max(x+z) (S1 "
                                      "anterior-superior rim; the coarse mesh's anterior tip)"),
        "body_posterior_superior": (p, f"{mesh_name}: largest mid-sagittal section loop: vertex max(z-x) (S1 "
                                       "posterior-superior rim; no sacral canal at y = 0 in the mesh)"),
        "endplate_superior_centre": (0.5 * (a + p), f"{mesh_name}: midpoint of body_anterior_superior and "
                                                    "body_posterior_superior (S1 superior end plate)"),
        "endplate_superior_below_L5": (foot, f"{mesh_name}: foot of the perpendicular from L5 "
                                             "endplate_inferior_centre on the S1 end-plate line (body_posterior_superior "
                                             "-> body_anterior_superior)"),
    }


def section_overlaps(meshes: dict, chain: list) -> dict:
    """Adjacent vertebrae in the mid-sagittal plane: vertices of one section loop inside the other's
    (bodies and posterior arches separately) and the smallest body-to-body distance."""
    from matplotlib.path import Path as MPath

    def split(lev):
        loops = dg.midsagittal_loops(*meshes[lev])
        if lev == "sacrum":
            return loops, []
        body, arch = dg.split_anterior_posterior(loops, lev)
        return [body], [arch]

    out = {}
    for up, lo in zip(chain[:-1], chain[1:]):
        bu, au = split(up)
        bl, al = split(lo)
        rec = {}
        for kind, A, B in (("bodies", bu, bl), ("arches", au, al)):
            n = 0
            for la in A:
                for lb in B:
                    n += int(MPath(la[:, [0, 2]]).contains_points(lb[:, [0, 2]]).sum())
                    n += int(MPath(lb[:, [0, 2]]).contains_points(la[:, [0, 2]]).sum())
            rec[f"{kind}_vertices_inside_other"] = n
        rec["min_body_distance_m"] = float(min(np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2).min()
                                               for a in bu for b in bl))
        out[f"{up}-{lo}"] = rec
    return out


def inclination_deg(pos: dict, level: str, end: str) -> float:
    """Sagittal inclination of an end-plate line (anterior minus posterior rim), deg from the +x axis,
    positive when the anterior rim is higher."""
    v = pos[(level, f"body_anterior_{end}")] - pos[(level, f"body_posterior_{end}")]
    return float(np.degrees(np.arctan2(v[2], v[0])))


def curve_angles(pos: dict) -> dict:
    """Cobb-type end-plate angles (deg) of a landmark dict {(body, name): point}, see provenance."""
    out = {}
    if ("C2", "body_anterior_inferior") in pos:
        out["cervical_lordosis_C2inf_C7inf_deg"] = inclination_deg(pos, "C2", "inferior") - \
            inclination_deg(pos, "C7", "inferior")
    out["thoracic_kyphosis_T1sup_T12inf_deg"] = inclination_deg(pos, "T12", "inferior") - \
        inclination_deg(pos, "T1", "superior")
    out["thoracic_kyphosis_T4sup_T12inf_deg"] = inclination_deg(pos, "T12", "inferior") - \
        inclination_deg(pos, "T4", "superior")
    out["lumbar_lordosis_L1sup_S1sup_deg"] = inclination_deg(pos, "L1", "superior") - \
        inclination_deg(pos, "sacrum", "superior")
    out["sacral_slope_deg"] = -inclination_deg(pos, "sacrum", "superior")
    return out


def segmental_angles(pos: dict, chain: list) -> dict:
    """Per level: disc wedge angle (upper inferior vs lower superior end plate, positive = lordotic, i.e.
    upper extended) and end-plate centre distance."""
    out = {}
    for up, lo in zip(chain[:-1], chain[1:]):
        ang = inclination_deg(pos, up, "inferior") - inclination_deg(pos, lo, "superior")
        dist = float(np.linalg.norm(pos[(up, "endplate_inferior_centre")] - pos[(lo, "endplate_superior_centre")]))
        out[f"{up}-{lo}"] = {"wedge_deg": ang, "centre_distance_m": dist,
                             "dz_m": float(pos[(up, "endplate_inferior_centre")][2] -
                                           pos[(lo, "endplate_superior_centre")][2])}
        if (lo, "endplate_superior_below_L5") in pos:
            out[f"{up}-{lo}"]["distance_to_endplate_superior_below_L5_m"] = float(np.linalg.norm(
                pos[(up, "endplate_inferior_centre")] - pos[(lo, "endplate_superior_below_L5")]))
    return out


# ----------------------------------------------------------------------------------------------
# Derivation
# ----------------------------------------------------------------------------------------------
def pearsall_weights() -> dict:
    """ASSUMPTION: Pearsall 1996's end values (1.1 % at T1, 2.6 % at L5) linearly interpolated over the
    17 levels T1..L5 (k = 0..16): w_k = 1.1 + 1.5 k / 16 [% body mass]."""
    n = len(SPINE_ORDER) - 1
    return {lev: PEARSALL_T1 + (PEARSALL_L5 - PEARSALL_T1) * k / n for k, lev in enumerate(SPINE_ORDER)}


def hyoid_tlspine_cross_check(shared: Path, origin: np.ndarray) -> dict:
    """Landmarks of HYOID's own tlspine.vtp shells T2..L5 + sacrum in our frame (HYOID pose)."""
    data = dg.load_bodies(shared)
    m = data["meshes"]["T1"]
    mesh = dg.read_vtp(shared / dg.HYOID_REL / "Geometry" / "tlspine.vtp")
    tris = dg.triangulate(mesh)
    pts = mesh["points"] @ m["R"].T + m["t"] - origin
    labels = dg.connected_components(len(pts), tris)
    comps = []
    for k in range(labels.max() + 1):
        idx = np.where(labels == k)[0]
        comps.append((float(pts[idx, 2].mean()), k, len(idx)))
    comps.sort(reverse=True)
    shells = [k for _, k, n in comps if n == 212]
    sacrum = [k for _, k, n in comps if n > 400]
    if len(shells) != 17 or len(sacrum) != 1:
        raise ValueError(f"tlspine.vtp: expected 17 vertebra shells and one sacrum, got {len(shells)} / {len(sacrum)}")
    out = {"shells": {}, "landmarks": {}}
    prev = None
    for lev, k in zip(SPINE_ORDER + ["sacrum"], shells + sacrum):
        idx = np.where(labels == k)[0]
        remap = -np.ones(len(pts), dtype=int)
        remap[idx] = np.arange(len(idx))
        T = remap[tris[np.all(labels[tris] == k, axis=1)]]
        P = pts[idx]
        out["shells"][lev] = (P, T)
        lm = sacrum_landmarks(P, T, "tlspine", prev) if lev == "sacrum" else vertebra_landmarks(P, T, lev, "tlspine")
        prev = lm
        for name, (p, _) in lm.items():
            out["landmarks"][(lev, name)] = p
    return out


def derive(shared: Path) -> dict:
    """Run the whole derivation (see module docstring); returns rows and diagnostics."""
    hyoid = dg.derive(shared)  # cervical geometry as committed (origin, T1 landmarks and inertia)
    origin = hyoid["origin_unshifted"]
    t1_mesh = hyoid["data"]["meshes"]["T1"]
    ours_t1 = t1_mesh["points"] - origin
    myo = load_myotorso(shared)
    geoms = myo["geoms"]
    for f in [MESH_OF[lev] for lev in ["T1"] + LEVELS]:
        top = geoms[f]["topology"]
        if top["open_or_nonmanifold_edges"] or top["orientation_defects"]:
            raise ValueError(f"{f}: mesh not closed / not consistently oriented: {top}")

    # --- registration of MyoTorso's T1 onto ours -------------------------------------------------
    src_t1 = geoms[MESH_OF["T1"]]["points"]
    fit = match_shapes(src_t1, ours_t1)
    if not fit["bijective"] or fit["max"] > REGISTRATION_TOL:
        raise ValueError(f"T1 registration failed: largest residual {fit['max']:.3g} m, bijective={fit['bijective']}")
    s, R, t = fit["s"], fit["R"], fit["t"]
    rigid_s, rigid_R, rigid_t = similarity_fit(src_t1, ours_t1[fit["pairs"]], scale=False)
    rigid_res = np.linalg.norm(src_t1 @ rigid_R.T + rigid_t - ours_t1[fit["pairs"]], axis=1)

    def to_ours(p):
        return s * np.asarray(p) @ R.T + t

    meshes = {lev: (to_ours(geoms[MESH_OF[lev]]["points"]), geoms[MESH_OF[lev]]["tris"]) for lev in ["T1"] + LEVELS}

    # each MyoTorso vertebra mesh vs the corresponding tlspine shell (after registration): same shape?
    tl = hyoid_tlspine_cross_check(shared, origin)
    shape_check, pose_diff = {}, {}
    for lev in SPINE_ORDER:
        P, _ = meshes[lev]
        Q, _ = tl["shells"][lev]
        f = match_shapes(P, Q, start_angles_deg=np.arange(-30.0, 30.1, 5.0))
        shape_check[lev] = {"scale": f["s"], "max_residual_m": f["max"], "bijective": f["bijective"]}
        pose_diff[lev] = {"sagittal_rotation_deg": sagittal_angle_deg(f["R"]),
                          "centroid_shift_m": (Q.mean(0) - P.mean(0)).tolist()}

    # --- landmarks -------------------------------------------------------------------------------
    rows = []
    prev = None
    for lev in ["T1"] + LEVELS:
        P, T = meshes[lev]
        lm = sacrum_landmarks(P, T, MESH_OF[lev], prev) if lev == "sacrum" else vertebra_landmarks(P, T, lev, MESH_OF[lev])
        prev = lm
        for name, (p, meth) in lm.items():
            rows.append((lev, name, np.asarray(p, dtype=float), meth))
    t1_check = {}
    committed = {(b, n): p for b, n, p, _ in hyoid["landmarks"]}
    for b, n, p, _ in rows:
        if b == "T1" and (b, n) in committed:
            t1_check[n] = float(np.linalg.norm(p - committed[(b, n)]))
    rows_out = [r for r in rows if r[0] != "T1"]

    # --- bodies: lumbar and sacrum from MyoTorso ---------------------------------------------------
    chris = christophy_inertials(shared)
    chain_rel = f"{MYO_REL}/{CHAIN}".replace("reference_sources/", "")
    body_rows, checks = [], {}
    for lev in LUMBAR + ["sacrum"]:
        b = myo["bodies"][MYO_BODY[lev]]
        ine = b["inertial"]
        Rb = R @ b["X"][:3, :3] @ ine["R"]
        inertia = Rb @ np.diag(ine["diag"]) @ Rb.T
        cg = to_ours(b["X"][:3, :3] @ ine["pos"] + b["X"][:3, 3])
        c = chris[MYO_BODY[lev]]
        # OpenSim body-frame inertia of MyoTorso (inertial quat applied) vs Christophy .osim
        I_body = ine["R"] @ np.diag(ine["diag"]) @ ine["R"].T
        checks[lev] = {"mass_equal": bool(abs(c["mass"] - ine["mass"]) < 1e-12),
                       "mass_center_equal": bool(np.allclose(c["mass_center"], ine["pos"], atol=1e-12)),
                       "inertia_equal": bool(np.allclose(c["inertia"], I_body, atol=1e-9))}
        cite = f"{chain_rel} line {ine['line']} ({MYO_BODY[lev]} inertial)"
        ccite = f"{CHRIS_OSIM} line {c['line']}"
        body_rows.append({
            "body": lev, "mass": ine["mass"], "cg": cg, "I": 0.5 * (inertia + inertia.T),
            "src": (f"MyoTorso {cite}: mass {ine['mass']:g} kg (same in Christophy 2012 {ccite})",
                    f"MyoTorso {cite}: inertial pos in the {MYO_BODY[lev]} body frame composed down the chain and "
                    "registered (similarity x1/0.87 onto our T1)",
                    f"MyoTorso {cite}: diaginertia rotated by the inertial quat and the body orientation into our "
                    "axes, not scaled (same in Christophy .osim)")})

    # --- bodies: thoracic, ASSUMPTION ------------------------------------------------------------
    torso = myo["bodies"]["torso"]
    tin = torso["inertial"]
    torso_cg = to_ours(torso["X"][:3, :3] @ tin["pos"] + torso["X"][:3, 3])
    Rt = R @ torso["X"][:3, :3] @ tin["R"]
    torso_I = Rt @ np.diag(tin["diag"]) @ Rt.T
    t1_row = next(r for r in hyoid["bodies"] if r["body"] == "T1")
    w = pearsall_weights()
    wsum = sum(w[lev] for lev in THORACIC)
    m_rest = tin["mass"] - t1_row["mass"]
    masses = {lev: m_rest * w[lev] / wsum for lev in THORACIC}
    vol, cen, Iu = {}, {}, {}
    for lev in THORACIC:
        vol[lev], cen[lev], Iu[lev] = dg.mesh_inertia(*meshes[lev])
    msum = sum(masses.values())
    d = (tin["mass"] * torso_cg - t1_row["mass"] * t1_row["cg"] -
         sum(masses[lev] * cen[lev] for lev in THORACIC)) / msum
    d[1] = 0.0  # mid-sagittal (the y part is the sacrum-quaternion tilt, < 0.1 mm)
    tcite = f"{chain_rel} line {tin['line']} (torso inertial: {tin['mass']:g} kg, rigid T1-T12 + rib cage)"
    thor_rows = []
    for lev in THORACIC:
        m = masses[lev]
        thor_rows.append({
            "body": lev, "mass": m, "cg": cen[lev] + d, "I": m / vol[lev] * Iu[lev],
            "src": (f"ASSUMPTION: MyoTorso {tcite} minus our T1 ({t1_row['mass']:.4f} kg) split over T2-T12 in "
                    f"proportion to w = 1.1 + 1.5 k/16 % (k = {SPINE_ORDER.index(lev)}; linear interpolation of "
                    "Pearsall 1996's 1.1 % at T1 and 2.6 % at L5, literature.md); no per-vertebra source mass",
                    f"ASSUMPTION: centroid of the registered {MESH_OF[lev]} + common offset "
                    f"({d[0] * 1e3:.1f}, 0, {d[2] * 1e3:.1f}) mm that gives T1 (ours) + T2-T12 the MyoTorso torso CG",
                    f"ASSUMPTION: uniform-density solid of the registered {MESH_OF[lev]} scaled to the assumed mass "
                    "(method of derive_geometry.py for C1-C7, T1), about the CG; no per-vertebra source inertia")})
    body_rows = thor_rows + body_rows

    # diagnostics of the thoracic assumption: can the torso inertia be conserved by slices?
    Ipar = np.zeros((3, 3))
    for m, c in [(t1_row["mass"], t1_row["cg"])] + [(r["mass"], r["cg"]) for r in thor_rows]:
        rr = c - torso_cg
        Ipar += m * ((rr @ rr) * np.eye(3) - np.outer(rr, rr))
    remainder = torso_I - Ipar - t1_row["I"]
    joint_centres = {}
    for i, lev in enumerate(LUMBAR):
        lower = LUMBAR[i + 1] if i + 1 < len(LUMBAR) else "S1"
        joint_centres[f"{lev}-{lower}"] = to_ours(myo["bodies"][MYO_BODY[lev]]["X"][:3, 3]).tolist()
    slice_check = {}
    for lev in LUMBAR + ["sacrum"]:
        dgl = np.sort(myo["bodies"][MYO_BODY[lev]]["inertial"]["diag"])
        slice_check[lev] = {"largest_minus_sum_of_others_kgm2": float(dgl[2] - dgl[0] - dgl[1]),
                            "relative": float((dgl[2] - dgl[0] - dgl[1]) / dgl[2])}
    lumbar_cg_offset = {}
    for lev in LUMBAR:
        _, c, _ = dg.mesh_inertia(*meshes[lev])
        cg = next(r["cg"] for r in body_rows if r["body"] == lev)
        lumbar_cg_offset[lev] = (cg - c).tolist()

    # --- symmetrise, order ---------------------------------------------------------------------------
    order = {lev: i for i, lev in enumerate(LEVELS)}
    body_rows.sort(key=lambda r: order[r["body"]])
    rows_out, body_rows, _, asym = dg.symmetrise(rows_out, body_rows, [])
    pos = {(b, n): p for b, n, p, _ in rows_out}
    cerv = {(b, n): p for b, n, p, _ in hyoid["landmarks"]}
    allpos = {**cerv, **pos}
    tl_pos = {**cerv, **tl["landmarks"]}
    chain = ["T1"] + LEVELS
    return {
        "hyoid": hyoid, "myo": myo, "landmarks": rows_out, "bodies": body_rows, "meshes": meshes,
        "tlspine": tl,
        "diag": {
            "registration": {"scale": s, "one_over_scale": 1.0 / s, "R": R, "t": t, "max_residual_m": fit["max"],
                             "rms_residual_m": fit["rms"], "n_pairs": int(len(src_t1)),
                             "sagittal_rotation_deg": sagittal_angle_deg(R), "off_sagittal_deg": off_sagittal_deg(R),
                             "rigid_only_max_residual_m": float(rigid_res.max()),
                             "rigid_only_rms_residual_m": float(np.sqrt(np.mean(rigid_res ** 2)))},
            "t1_landmarks_vs_committed_m": t1_check,
            "mesh_identity_vs_tlspine": shape_check,
            "pose_difference_tlspine_minus_myotorso": pose_diff,
            "christophy_equal": checks,
            "torso": {"mass": tin["mass"], "cg": torso_cg, "I": torso_I},
            "thoracic_masses": masses, "pearsall_w": w, "cg_offset_d": d,
            "torso_inertia_remainder": remainder,
            "lumbar_cg_minus_mesh_centroid_m": lumbar_cg_offset,
            "lumbar_joint_centres_m": joint_centres,
            "slice_check": slice_check,
            "max_left_right_asymmetry_m": asym,
            "curve": curve_angles(allpos),
            "curve_hyoid_tlspine_pose": curve_angles(tl_pos),
            "segments": segmental_angles(allpos, chain),
            "section_overlaps": section_overlaps(meshes, chain),
            "segments_hyoid_tlspine_pose": segmental_angles(tl_pos, chain),
        },
    }


# ----------------------------------------------------------------------------------------------
# Output
# ----------------------------------------------------------------------------------------------
def write_outputs(res: dict, shared: Path, out: Path) -> None:
    """Write thoracolumbar_bodies.csv, thoracolumbar_landmarks.csv and thoracolumbar_provenance.yaml."""
    import yaml

    out.mkdir(parents=True, exist_ok=True)
    brows = []
    for r in res["bodies"]:
        I = r["I"]
        brows.append([r["body"], dg.fmt_mass(r["mass"]), *map(dg.fmt_length, r["cg"]),
                      *map(dg.fmt_inertia, (I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2])), *r["src"]])
    dg._write_csv(out / "thoracolumbar_bodies.csv", dg.BODIES_COLUMNS, brows)
    dg._write_csv(out / "thoracolumbar_landmarks.csv", dg.LANDMARK_COLUMNS,
                  [[b, n, *map(dg.fmt_length, p), meth] for b, n, p, meth in res["landmarks"]])
    text = yaml.safe_dump(provenance(res, shared), sort_keys=False, allow_unicode=True, width=100)
    (out / "thoracolumbar_provenance.yaml").write_text(text, encoding="utf-8")


def _r(v, nd=4):
    return dg._r(v, nd)


def provenance(res: dict, shared: Path) -> dict:
    """Provenance record: sources (SHA-1), what they contain, choices, registration, curve, gaps."""
    diag = res["diag"]
    mdir, cdir = shared / MYO_REL, shared / CHRIS_REL
    files = [mdir / "README.md", mdir / CHAIN, mdir / ASSETS] + \
        [mdir / "meshes" / MESH_OF[lev] for lev in ["T1"] + LEVELS] + \
        [cdir / "README.md", cdir / CHRIS_OSIM,
         shared / dg.HYOID_REL / dg.OSIM_NAME, shared / dg.HYOID_REL / "Geometry" / "tlspine.vtp",
         shared / LITERATURE]
    reg = diag["registration"]
    lit_line = next(i + 1 for i, line in enumerate((shared / LITERATURE).read_text(encoding="utf-8").splitlines())
                    if "Pearsall" in line)
    masses = {r["body"]: r["mass"] for r in res["bodies"]}
    rem = diag["torso_inertia_remainder"]
    return {
        "description": "Thoracolumbar bodies (T2-T12, L1-L5, sacrum) and vertebral landmarks of spine_model in the "
                       "model frame of spine_model/data/landmarks.csv, registered onto its T1.",
        "generated_by": "scripts/derive_thoracolumbar_geometry.py (deterministic; imports scripts/derive_geometry.py)",
        "outputs": ["spine_model/data/thoracolumbar_bodies.csv", "spine_model/data/thoracolumbar_landmarks.csv",
                    "spine_model/data/thoracolumbar_provenance.yaml"],
        "sources": {
            "files": [{"path": str(f.relative_to(shared)), "sha1": dg.sha1_file(f)} for f in files],
            "myotorso": {
                "citation": "Walia R et al. (2025) MyoBack, bioRxiv doi:10.1101/2025.03.13.643057; converted from "
                            "Christophy et al. 2012 (Lumbar_C_210)",
                "commit": dg.source_commit(mdir / "README.md"), "licence": "Apache-2.0",
                "contains": "MJCF tree sacrum (7.486 kg) -> lumbar5..lumbar1 (1.824/1.799/1.670/1.689/1.677 kg) -> "
                            "torso (18.619 kg, ONE RIGID BODY: T1-T12 thoracic1_s..thoracic12_s.stl and the rib cage "
                            "thorax.stl are visual geoms only, no thoracic joints; torso is rigidly attached to "
                            "lumbar1, i.e. T12-L1 is rigid) plus a 0.01 kg Abdomen helper body (ignored); "
                            "diagonal inertias with inertial quats; lumbar joints L5-S1 (3 coordinates) and "
                            "L4-L5..L1-L2 (slaved by polycoef equalities); 210 muscles (not used here); meshes "
                            "binary STL in m, 212 vertices per vertebra, 192 for the sacrum",
            },
            "christophy_osim": {
                "citation": "Christophy M, Faruk Senan NA, Lotz JC, O'Reilly OM (2012) Biomech Model Mechanobiol "
                            "11:19-34",
                "commit": dg.source_commit(cdir / "README.md"),
                "contains": "OpenSim 2.x skeleton (no muscles): ground, pelvis (0 kg), sacrum, lumbar5..lumbar1, torso "
                            "with the same masses, mass centres and inertias as MyoTorso (checked below); display "
                            "scale_factors 0.87 on the lumbar and torso VisibleObjects; joint frames differ from "
                            "MyoTorso (lumbar body orientations 0 instead of MyoTorso's euler -0.3/0.2/0.2/0/0.2 rad, "
                            "other offsets); its .vtp meshes are not in the repository",
                "equal_to_myotorso": diag["christophy_equal"],
                "use": "cross-check of the inertial values only (MyoTorso's frames are used: its meshes are present "
                       "and were placed with them)",
            },
            "hyoid_tlspine": {
                "contains": "tlspine.vtp (HYOID 70 kg rigid 'spine' body): 30 closed shells = T1-T12, L1-L5 (212 "
                            "vertices each), 12 thoracic disc plates (26 vertices) and a 452-vertex sacrum, already "
                            "in our frame; no masses or inertias per vertebra",
                "use": "our T1 (via derive_geometry.py) and a cross-check of the curve in HYOID's own pose",
            },
            "literature": {"file": LITERATURE, "line": lit_line,
                           "value": "Pearsall et al. 1996, Ann Biomed Eng 24:198-210 (abstract): trunk mass per level "
                                    "1.1 % of body mass at T1 rising to 2.6 % at L5; whole trunk 41.6 %"},
        },
        "frames": {
            "ours": "x anterior, y left, z superior; origin = T1 superior end-plate centre (landmarks.csv)",
            "myotorso_composition": "body pose = parent pose x (pos, quat or euler), euler = MuJoCo default eulerseq "
                                    "xyz (intrinsic) in rad; mesh vertices x geom pos/quat in the body frame. Angles "
                                    "are read as radians: myotorso.xml's compiler tag omits 'angle' (its scene include "
                                    "is not copied) while the joint ranges (e.g. flex_extension -1.35..0.7538) only make "
                                    "sense in rad and myotorso_abdomen.xml states angle=\"radian\". The sacrum quat "
                                    "(0.707035 0.707179 0 0, a 90.0117 deg turn about x) maps OpenSim y-up onto MuJoCo "
                                    "z-up, so the MuJoCo world has our axes up to the registration",
            "composition_check": "one-off check (not needed to rerun): MuJoCo 4.0.1 mj_forward of the chain (sites, "
                                 "includes and classes stripped, compiler angle=radian) puts every mesh vertex within "
                                 "8e-9 m of this script's composition",
        },
        "registration": {
            "method": "MyoTorso thoracic1_s.stl (composed into the MuJoCo world) mapped onto our T1 (top shell of "
                      "HYOID tlspine.vtp in our frame, as in derive_geometry.py) by the least-squares similarity "
                      "transform over the 212 vertex pairs (Umeyama); pairs from iterative closest points, checked "
                      "one-to-one. p_ours = s R p_myotorso + t",
            "why_similarity": "every MyoTorso vertebra mesh is a tlspine.vtp shell scaled by 0.87 (see "
                              "mesh_identity_vs_tlspine), so the scale restores HYOID's size and makes T1 coincide "
                              "exactly; a rigid fit leaves the size mismatch (rigid_only residual below)",
            "scale": _r(reg["scale"], 7), "one_over_scale": _r(reg["one_over_scale"], 7),
            "rotation_about_y_deg": _r(reg["sagittal_rotation_deg"], 5),
            "off_sagittal_rotation_deg": _r(reg["off_sagittal_deg"], 4),
            "rotation_matrix": _r(reg["R"].tolist(), 7), "translation_m": _r(reg["t"].tolist(), 7),
            "residual_max_m": _r(reg["max_residual_m"], 3), "residual_rms_m": _r(reg["rms_residual_m"], 3),
            "rigid_only_residual_max_m": _r(reg["rigid_only_max_residual_m"], 3),
            "rigid_only_residual_rms_m": _r(reg["rigid_only_rms_residual_m"], 3),
            "t1_landmarks_recomputed_vs_landmarks_csv_max_m": _r(max(diag["t1_landmarks_vs_committed_m"].values()), 3),
            "mesh_identity_vs_tlspine": _r(diag["mesh_identity_vs_tlspine"], 6),
        },
        "bodies": {
            "L1-L5, sacrum": "MyoTorso inertials (myotorso_chain.xml lines cited per row): mass as given, CG = inertial "
                             "pos composed and registered (scaled 1/0.87 with the skeleton), inertia = diaginertia "
                             "rotated by the inertial quat and the body orientation, NOT scaled. They look like "
                             "trunk-slice values (soft tissue included), not bone: the CGs lie anterior of the "
                             "vertebral body (lumbar_results) and the largest principal moment equals the sum of the "
                             "other two within 0.6 % (planar slices). Where Christophy's numbers come from is not "
                             "stated in the source files",
            "sacrum": "MyoTorso sacrum 7.486 kg at the sacrum frame origin (about 12 cm anterior of the sacrum bone); "
                      "the Christophy pelvis body has 0 kg, so pelvis / iliac mass is lumped into the sacrum "
                      "(inferred from the 0 kg pelvis and the CG location; not documented)",
            "T2-T12": "ASSUMPTION (no per-vertebra source data): see the rows' *_source texts and "
                      "thoracic_assumption below",
            "symmetry": "symmetrised with derive_geometry.symmetrise (mid-sagittal points and CGs y = 0, Ixy = Iyz = 0); "
                        f"largest change {diag['max_left_right_asymmetry_m'] * 1e3:.3f} mm",
        },
        "lumbar_results": {
            "cg_minus_vertebra_mesh_centroid_m": _r(diag["lumbar_cg_minus_mesh_centroid_m"], 4),
            "principal_moment_largest_minus_sum_of_others": _r(diag["slice_check"], 3),
            "source_joint_centres_m": _r(diag["lumbar_joint_centres_m"], 6),
            "source_joint_centres_note": "MyoTorso lumbar joints sit at the child body origins (joint pos 0 0 0): "
                                         "lumbar5 = L5-S1 ... lumbar1 = L1-L2, registered into our frame; T12-L1 "
                                         "and all thoracic levels have no joint in the source (rigid torso)",
        },
        "thoracic_assumption": {
            "mass_rule": "m_i = (M_torso - m_T1) w_i / sum_{T2..T12} w_j, w_k = 1.1 + 1.5 k/16 (% body mass; k = 0 "
                         "T1 ... 16 L5): linear interpolation of Pearsall 1996's two stated end values (only these "
                         "are in literature.md); conserves the MyoTorso torso mass with our T1 (0.7386 kg) included",
            "M_torso_kg": diag["torso"]["mass"],
            "weights_percent": _r(diag["pearsall_w"], 5),
            "cg_rule": "centroid of the registered vertebra mesh + one common offset d so that m_T1 cg_T1 + sum m_i "
                       "cg_i = M_torso cg_torso (the y part of d set to 0)",
            "cg_offset_d_m": _r(diag["cg_offset_d"].tolist(), 4),
            "torso_cg_ours_m": _r(diag["torso"]["cg"].tolist(), 5),
            "torso_inertia_ours_kgm2": _r(diag["torso"]["I"].tolist(), 4),
            "inertia_rule": "uniform solid of the vertebra mesh scaled to the assumed mass (as for C1-C7, T1). The "
                            "torso inertia cannot be conserved by slices along T1-T12: the slices' point-mass terms "
                            "alone exceed the torso's moment about the lateral (y) axis, leaving a negative "
                            "remainder (torso_inertia_remainder_kgm2)",
            "torso_inertia_remainder_kgm2": _r(rem.tolist(), 4),
            "torso_inertia_remainder_eigenvalues": _r(np.linalg.eigvalsh(rem).tolist(), 4),
            "alternative_not_used": {
                "rule": "w_k x (MyoTorso L5 mass / 2.6 %) = w_k x 70.15 kg (treats Christophy's L5 as Pearsall's "
                        "2.6 %); gives T2..T12 0.84-1.50 kg, 13.6 kg for T1-T12 instead of the torso's 18.6 kg",
                "masses_kg": _r({lev: diag["pearsall_w"][lev] * masses["L5"] / PEARSALL_L5 for lev in THORACIC}, 4),
            },
            "consequences": "T12 (assumed) is heavier than L1 (source); the thoracic inertias are bone-shaped "
                            "(about 1e-4..1e-3 kg m^2) while the lumbar ones are trunk slices (5e-3..1.8e-2 kg m^2)",
        },
        "landmark_methods": {
            "vertebrae": "derive_geometry.py functions on the y = 0 section of each registered mesh: "
                         "split_anterior_posterior (body / arch loops), vertebral_body_landmarks (diagonal rim "
                         "extremes, end-plate centre = rim midpoint, posterior_wall_superior), "
                         "posterior_arch_landmarks (lamina and spinous points)",
            "sacrum": "largest y = 0 section loop of sacrum.stl: S1 anterior-superior rim max(x+z), posterior-superior "
                      "rim max(z-x), end-plate centre = midpoint. The coarse mesh's top outline runs from the dorsal "
                      "surface (no sacral canal at y = 0) to an anterior tip 2-3 cm in front of L5, so the midpoint "
                      "lies anterior of L5; endplate_superior_below_L5 = foot of the perpendicular from L5's "
                      "endplate_inferior_centre on that line (for an L5-S1 disc)",
            "not_derived": "facets (the cervical criterion |n_z| >= 0.5 does not fit the near-vertical thoracic "
                           "(coronal) and lumbar (sagittal) facets), sacrum inferior / posterior landmarks",
        },
        "curve": {
            "definitions": "inclination of an end plate = atan2(dz, dx) of (anterior rim - posterior rim) in the "
                           "sagittal plane; lordosis = inclination(upper) - inclination(lower) (positive when the "
                           "upper end plate is extended relative to the lower); kyphosis = -(that). Cervical C2-C7: "
                           "C2 and C7 inferior end plates (as geometry_provenance.yaml); thoracic T1-T12: T1 superior "
                           "and T12 inferior end plates (T4-T12 also given); lumbar L1-S1: L1 superior and S1 superior "
                           "end plates; sacral slope = angle of the S1 end plate to the horizontal (anterior rim low "
                           "positive)",
            "this_model_myotorso_pose_deg": _r(diag["curve"], 6),
            "hyoid_tlspine_pose_deg": _r(diag["curve_hyoid_tlspine_pose"], 6),
            "source_stated_values": "none: no file in reference_sources, the seed paper or literature.md states a "
                                    "lordosis / kyphosis / sacral-slope value",
            "segments": _r(diag["segments"], 4),
            "segments_hyoid_tlspine_pose": _r(diag["segments_hyoid_tlspine_pose"], 4),
            "pose_difference_tlspine_minus_myotorso": _r(diag["pose_difference_tlspine_minus_myotorso"], 4),
        },
        "missing": [
            "Per-vertebra thoracic masses, CGs and inertias: in no source (T2-T12 rows are the labelled assumption).",
            "What MyoTorso's 18.619 kg torso contains (arms, head-neck?) is not documented; our head and neck are "
            "separate bodies, so if the torso includes them they are counted twice.",
            "Rib cage, sternum, scapulae, clavicles: not separate bodies in MyoTorso / Christophy (in the rigid torso); "
            "here their mass is whatever the torso mass holds, spread over T2-T12; HYOID's ribcage / scapula / "
            "clavicle bodies are 1 kg placeholders (not used).",
            "Pelvis / iliacs: lumped into the MyoTorso sacrum (Christophy pelvis body 0 kg).",
            "Thoracic motion: MyoTorso's thorax is one rigid body (T1-T12 and T12-L1 without joints): the thoracic "
            "curve is its fixed visual placement of the vertebra meshes.",
            "Scale: the source masses and inertias belong to the 0.87-scaled skeleton and are not rescaled with it "
            f"(a geometrically similar rescaling would be mass x {reg['scale'] ** 3:.3f}, inertia x "
            f"{reg['scale'] ** 5:.3f}; not applied, no data).",
            "Facet landmarks are not derived; no joints.csv rows (lumbar source joint centres are listed under "
            "lumbar_results, thoracic levels have none in the source).",
        ],
    }


# ----------------------------------------------------------------------------------------------
# Figure
# ----------------------------------------------------------------------------------------------
def figure(res: dict, path: Path) -> None:
    """Sagittal view of the whole spine: mesh sections (grey), end plates and CGs of landmarks.csv (cervical)
    and of this derivation, HYOID tlspine pose as a dashed line for comparison."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    hy = res["hyoid"]
    cerv = {(b, n): p for b, n, p, _ in hy["landmarks"]}
    pos = {(b, n): p for b, n, p, _ in res["landmarks"]}
    allpos = {**cerv, **pos}
    fig, ax = plt.subplots(figsize=(8, 12))
    origin = hy["origin_unshifted"]
    for lab, m in hy["data"]["meshes"].items():
        for L in dg.midsagittal_loops(m["points"] - origin, m["tris"]):
            ax.fill(L[:, 0] * 1e3, L[:, 2] * 1e3, fc="0.85", ec="0.5", lw=0.4)
    for lev in LEVELS:
        P, T = res["meshes"][lev]
        for L in dg.midsagittal_loops(P, T):
            ax.fill(L[:, 0] * 1e3, L[:, 2] * 1e3, fc="#f3d9b1", ec="0.5", lw=0.4)
    levels = ["C2", "C3", "C4", "C5", "C6", "C7", "T1"] + LEVELS
    centres = []
    for lev in levels:
        for end in ("superior", "inferior"):
            a, p = allpos.get((lev, f"body_anterior_{end}")), allpos.get((lev, f"body_posterior_{end}"))
            if a is None or p is None:
                continue
            col = "C0" if lev[0] == "C" or lev == "T1" else "C3"
            ax.plot([a[0] * 1e3, p[0] * 1e3], [a[2] * 1e3, p[2] * 1e3], "-", color=col, lw=1.5)
            centres.append(allpos[(lev, f"endplate_{end}_centre")])
        tip = allpos.get((lev, "spinous_tip"))
        if tip is not None:
            ax.plot(tip[0] * 1e3, tip[2] * 1e3, "k.", ms=3)
    c = np.array(centres)
    ax.plot(c[:, 0] * 1e3, c[:, 2] * 1e3, "-", color="k", lw=0.8, label="end-plate centres (this model)")
    tl = res["tlspine"]["landmarks"]
    tlc = [tl[(lev, f"endplate_{e}_centre")] for lev in LEVELS for e in ("superior", "inferior") if (lev, f"endplate_{e}_centre") in tl]
    tlc = np.array([cerv[("T1", "endplate_inferior_centre")]] + tlc)
    ax.plot(tlc[:, 0] * 1e3, tlc[:, 2] * 1e3, "--", color="0.4", lw=0.8, label="HYOID tlspine pose (not used)")
    for b in [r for r in hy["bodies"]] + res["bodies"]:
        ax.plot(b["cg"][0] * 1e3, b["cg"][2] * 1e3, "o", mfc="none", color="C2", ms=4 + 2 * np.sqrt(b["mass"]))
    ax.plot([], [], "o", mfc="none", color="C2", label="body CG (size ~ mass)")
    ax.plot([], [], "-", color="C0", label="end plates, landmarks.csv (C2-T1)")
    ax.plot([], [], "-", color="C3", label="end plates, thoracolumbar_landmarks.csv")
    cv = res["diag"]["curve"]
    txt = (f"C2-C7 lordosis {cv['cervical_lordosis_C2inf_C7inf_deg']:.1f} deg\n"
           f"T1-T12 kyphosis {cv['thoracic_kyphosis_T1sup_T12inf_deg']:.1f} deg "
           f"(T4-T12 {cv['thoracic_kyphosis_T4sup_T12inf_deg']:.1f})\n"
           f"L1-S1 lordosis {cv['lumbar_lordosis_L1sup_S1sup_deg']:.1f} deg\n"
           f"sacral slope {cv['sacral_slope_deg']:.1f} deg\n(end-plate angles; MyoTorso pose registered on HYOID T1)")
    foot = pos.get(("sacrum", "endplate_superior_below_L5"))
    if foot is not None:
        ax.plot(foot[0] * 1e3, foot[2] * 1e3, "x", color="C3", ms=5, label="S1 end plate below L5 centre")
    ax.text(0.98, 0.02, txt, transform=ax.transAxes, fontsize=8, va="bottom", ha="right",
            bbox={"fc": "white", "ec": "0.7", "lw": 0.5})
    ax.set_aspect("equal")
    ax.set_xlim(-120, 200)
    ax.set_xlabel("x anterior [mm]")
    ax.set_ylabel("z superior [mm] (origin: T1 superior end-plate centre)")
    ax.set_title("Whole spine, sagittal plane y = 0")
    ax.grid(lw=0.3)
    ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def print_summary(res: dict) -> None:
    reg = res["diag"]["registration"]
    print(f"registration: scale {reg['scale']:.6f} (1/{reg['one_over_scale']:.5f}), rotation about y "
          f"{reg['sagittal_rotation_deg']:.3f} deg, residual max {reg['max_residual_m'] * 1e6:.2f} um "
          f"rms {reg['rms_residual_m'] * 1e6:.2f} um (rigid only: max {reg['rigid_only_max_residual_m'] * 1e3:.2f} mm)")
    print("body    mass[kg]  CG [mm] (x y z)                 principal I [kg m^2]")
    for r in res["bodies"]:
        ev = np.linalg.eigvalsh(r["I"])
        print(f"{r['body']:6s} {r['mass']:8.4f}  " + " ".join(f"{v * 1e3:8.1f}" for v in r["cg"]) +
              "    " + " ".join(f"{v:.2e}" for v in ev))
    for k, v in res["diag"]["curve"].items():
        print(f"{k}: {v:.1f} (HYOID tlspine pose {res['diag']['curve_hyoid_tlspine_pose'][k]:.1f})")
    for lev, d in res["diag"]["segments"].items():
        print(f"  {lev}: wedge {d['wedge_deg']:6.1f} deg, end-plate centre distance {d['centre_distance_m'] * 1e3:5.1f} mm")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--shared", type=Path, default=dg.default_shared(), help="shared/ folder (default <repo>/../shared)")
    ap.add_argument("--out", type=Path, default=dg.default_out(), help="output folder (default <repo>/spine_model/data)")
    ap.add_argument("--figure", type=Path, default=None, help="write the sagittal whole-spine figure (PNG) here")
    ap.add_argument("--quiet", action="store_true", help="do not print the summary")
    args = ap.parse_args(argv)
    res = derive(args.shared)
    write_outputs(res, args.shared, args.out)
    if args.figure is not None:
        figure(res, args.figure)
    if not args.quiet:
        print_summary(res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
