#!/usr/bin/env python
"""Derive thoracolumbar (T2-T12, L1-L5, sacrum) inertial data and vertebral landmarks in the spine_model frame.

Usage::

    python -m derivation.thoracolumbar_geometry [--shared PATH] [--out DIR] [--figure PNG] [--quiet]

(default ``--shared <repo>/../shared``, ``--out <repo>/spine_model/model/data``; ``--figure`` optional, e.g.
``/tmp/whole_spine_sagittal.png``). Writes ``thoracolumbar_bodies.csv`` (columns of bodies.csv),
``thoracolumbar_landmarks.csv`` (layout of landmarks.csv) and ``thoracolumbar_provenance.yaml``.
Deterministic, same rounding as derivation/geometry.py (1e-7 m, 1e-9 kg, 1e-12 kg m^2).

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
  derivation/geometry.py) and, as a cross-check only, the rest of tlspine.vtp (HYOID's own rigid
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
  (the method used for C1-C7 and T1 in derivation/geometry.py), about the CG.

Landmarks
---------
Mid-sagittal section (y = 0) of each registered mesh with the functions of derivation/geometry.py: body
rims (diagonal extremes), end-plate centres (rim midpoints), posterior_wall_superior, lamina and
spinous points. Sacrum: S1 superior end plate from the largest section loop (anterior-superior max(x+z),
posterior-superior max(z-x), centre = midpoint) and ``endplate_superior_below_L5`` (foot of the
perpendicular from L5's inferior end-plate centre on that line; the coarse sacrum mesh reaches 2-3 cm
in front of L5). Everything is then symmetrised about y = 0 (derivation.geometry.symmetrise; facet normals
are mirrored as directions).

Facets (zygapophyseal joints T1-T2 ... L4-L5; function facet_contact_patches)
---------------------------------------------------------------------------
The cervical rule of derivation/geometry.py (exposed surface with |n_z| >= 0.5) does not fit the steep
thoracic and lumbar facets. In the registered MyoTorso pose the neighbouring meshes are in their
anatomical relation, and their articular processes meet (they interpenetrate by up to 4.1 mm at most
levels; T3-T4 right, T4-T5 left, T7-T8 and T11-T12 have gaps of 0.25-2.5 mm). Both meshes are sampled (1 mm) in the
region x < x_limit, |y| >= 3 mm, with x_limit = the more posterior of the two end-plate posterior rims
(y = 0) minus 3 mm (keeps the disc-side end-plate contacts out: they reach 1.1 mm behind the rim, the
facet patches start >= 6 mm behind it). Per side, a mesh's contact patch = its samples whose exact
signed distance to the other mesh (negative inside) is <= max(0, d_min) + 1.5 mm (d_min = the side's
smallest; 1.5 mm = derivation.geometry.CONTACT_BAND, the C1-C2 band). Upper patch centroid (area-weighted)
= ``facet_inferior_<side>``, lower patch centroid = ``facet_superior_<side>``, and
``facet_superior_normal_<side>`` = normal of the lower patch's area-weighted least-squares plane,
signed as the lower mesh's mean outward normal there: it points out of the lower vertebra's superior
articular surface towards the upper vertebra (the cervical sign convention; definition.facet_definitions
uses it as the contact axis). Thresholds, per-joint gaps, sample counts, angles, band sensitivity and
orientation checks: provenance ``facets``. T1's inferior facets stay those of landmarks.csv (not
rewritten; about 14 mm from T2's contact patch). L5-S1 gets none: sacrum.stl has no superior articular
processes (its top is one transverse ridge, >= 5.4 mm below L5's inferior processes).
"""
from __future__ import annotations

import re
import struct
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np


from derivation import geometry as dg
from derivation.common import run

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
    """Landmarks of a thoracic / lumbar vertebra (methods of derivation/geometry.py, see module doc)."""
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


# ----------------------------------------------------------------------------------------------
# Facets (zygapophyseal joints): contact patches of neighbouring registered meshes
# ----------------------------------------------------------------------------------------------
FACET_BAND = 1.5e-3
"""m: a surface sample belongs to the contact patch if its signed distance to the other vertebra's mesh is at
most max(0, smallest signed distance on that side) + FACET_BAND (same band as derivation.geometry.CONTACT_BAND)."""
FACET_MIN_ABS_Y = 3e-3
"""m: patch samples need |y| >= this (splits left / right; keeps the mid-line out). No patch sample lies at
|y| < 5.9 mm at any level (provenance facets.threshold_choice), so the value is not critical."""
FACET_POSTERIOR_MARGIN = 3e-3
"""m: patch samples need x < (more posterior of the two end-plate posterior rims at y = 0) - this margin. The
disc-side end-plate contacts reach at most 1.1 mm behind that rim, the facet patches start >= 6.2 mm behind it."""
FACET_BAND_SENSITIVITY = (1.0e-3, 2.0e-3)
"""m: bands for the sensitivity diagnostic only (provenance facets.per_joint.<joint>.band_sensitivity)."""
FACET_PROBE = 2e-3
"""m: step along +-n for the orientation diagnostic (derivative of the upper mesh's signed distance)."""
FACET_SEARCH_RADIUS = 8e-3
"""m: only region samples within this distance of the other mesh's surface (vertices and 1 mm samples) are
evaluated; farther ones are taken as outside it. The patch rule raises if an evaluated sample lies more than
this - 2 mm inside the other mesh (deepest found: 4.1 mm), since a deeper overlap would show evaluated samples
near that depth (1 mm sampling). L5 to the sacrum, the largest smallest gap, is 5.4 mm."""
FACET_SIDES = (("left", 1.0), ("right", -1.0))


def closest_point_distance(p: np.ndarray, points: np.ndarray, tris: np.ndarray) -> np.ndarray:
    """Exact Euclidean distance of each point p (N, 3) to a triangle mesh (see closest_points)."""
    return closest_points(p, points, tris)[0]


def closest_points(p: np.ndarray, points: np.ndarray, tris: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Exact closest points of p (N, 3) on a triangle mesh (closest point on a triangle, Ericson 2005,
    Real-Time Collision Detection 5.1.5): (distance (N,), closest point (N, 3), feature (N, 2) = (triangle,
    region) with region 0 face, 1 edge ab, 2 edge ac, 3 edge bc, 4 vertex a, 5 vertex b, 6 vertex c).

    The points are processed in spatially sorted chunks; a chunk only tests the triangles whose bounding box
    lies within the chunk's upper bound (largest distance of a chunk point to its nearest mesh vertex) of the
    chunk's bounding box, which cannot drop the closest triangle."""
    from scipy.spatial import cKDTree

    p = np.asarray(p, dtype=float)
    A, B, C = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    tlo, thi = np.minimum(np.minimum(A, B), C), np.maximum(np.maximum(A, B), C)
    vdist, _ = cKDTree(points).query(p)
    cell = np.floor(p / 4e-3).astype(np.int64)
    order = np.lexsort((cell[:, 2], cell[:, 1], cell[:, 0]))
    dist, closest, feature = np.empty(len(p)), np.empty((len(p), 3)), np.empty((len(p), 2), dtype=int)
    for s in range(0, len(p), 256):
        idx = order[s: s + 256]
        q = p[idx]
        gap = np.maximum(0.0, np.maximum(tlo - q.max(axis=0), q.min(axis=0) - thi))
        k = np.where(np.linalg.norm(gap, axis=1) <= vdist[idx].max() + 1e-12)[0]
        a, ab, ac, bc = A[k], B[k] - A[k], C[k] - A[k], C[k] - B[k]
        q = q[:, None, :]
        ap, bp, cp = q - a, q - B[k], q - C[k]
        d1, d2 = (ab * ap).sum(-1), (ac * ap).sum(-1)
        d3, d4 = (ab * bp).sum(-1), (ac * bp).sum(-1)
        d5, d6 = (ab * cp).sum(-1), (ac * cp).sum(-1)
        va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
        with np.errstate(divide="ignore", invalid="ignore"):
            den = va + vb + vc
            cpt = a + (vb / den)[..., None] * ab + (vc / den)[..., None] * ac  # face region (barycentric)
            t_bc = np.nan_to_num((d4 - d3) / ((d4 - d3) + (d5 - d6)))
            t_ac = np.nan_to_num(d2 / (d2 - d6))
            t_ab = np.nan_to_num(d1 / (d1 - d3))
        region = np.zeros(va.shape, dtype=int)
        # regions, later assignments take precedence: edges, then vertices
        for code, mask, value in (
                (3, (va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0), B[k] + t_bc[..., None] * bc),
                (2, (vb <= 0) & (d2 >= 0) & (d6 <= 0), a + t_ac[..., None] * ac),
                (1, (vc <= 0) & (d1 >= 0) & (d3 <= 0), a + t_ab[..., None] * ab),
                (6, (d6 >= 0) & (d5 <= d6), np.broadcast_to(C[k], cpt.shape)),
                (5, (d3 >= 0) & (d4 <= d3), np.broadcast_to(B[k], cpt.shape)),
                (4, (d1 <= 0) & (d2 <= 0), np.broadcast_to(a, cpt.shape))):
            cpt = np.where(mask[..., None], value, cpt)
            region = np.where(mask, code, region)
        dd = np.linalg.norm(cpt - q, axis=-1)
        j = dd.argmin(axis=1)
        r = np.arange(len(idx))
        dist[idx], closest[idx] = dd[r, j], cpt[r, j]
        feature[idx, 0], feature[idx, 1] = k[j], region[r, j]
    return dist, closest, feature


def winding_number(p: np.ndarray, points: np.ndarray, tris: np.ndarray) -> np.ndarray:
    """Generalised winding number of a closed, consistently outward-oriented triangle mesh at points p
    (Jacobson et al. 2013: sum of signed solid angles / 4 pi); 1 inside, 0 outside (2 where the mesh overlaps
    itself). The independent check of inside_by_rays (tests); too slow for the derivation itself."""
    A, B, C = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    out = np.empty(len(p))
    for s in range(0, len(p), 400):
        a, b, c = A - p[s: s + 400, None], B - p[s: s + 400, None], C - p[s: s + 400, None]
        la, lb, lc = (np.linalg.norm(x, axis=-1) for x in (a, b, c))
        num = (a * np.cross(b, c)).sum(-1)
        den = la * lb * lc + (a * b).sum(-1) * lc + (b * c).sum(-1) * la + (c * a).sum(-1) * lb
        out[s: s + 400] = 2 * np.arctan2(num, den).sum(axis=1) / (4 * np.pi)
    return out


RAY_DIRECTIONS = np.array([[1.0, 0.31, 0.97], [-0.43, 1.0, 0.21], [0.17, -0.57, -1.0]])
"""Three fixed, generic (not axis- or mesh-aligned) ray directions for inside_by_rays (normalised there)."""


def inside_by_rays(p: np.ndarray, points: np.ndarray, tris: np.ndarray) -> np.ndarray:
    """Inside test of points p against a closed triangle mesh: a point is inside when the ray from it crosses
    the surface an odd number of times for at least two of the three RAY_DIRECTIONS (majority vote against a
    ray grazing an edge). Each ray is tested (Moeller-Trumbore) only against the triangles whose bounding box
    across the ray contains the point. Agrees with the winding number (tests) except where a mesh overlaps
    itself (winding number 2: parity 'outside')."""
    p = np.atleast_2d(np.asarray(p, dtype=float))
    odd = np.zeros(len(p), dtype=int)
    for d in RAY_DIRECTIONS / np.linalg.norm(RAY_DIRECTIONS, axis=1)[:, None]:
        u = np.cross(d, [1.0, 0.0, 0.0] if abs(d[0]) < 0.9 else [0.0, 1.0, 0.0])
        u /= np.linalg.norm(u)
        v = np.cross(d, u)
        UV = points @ np.column_stack([u, v])
        lo, hi = UV[tris].min(axis=1), UV[tris].max(axis=1)
        puv = p @ np.column_stack([u, v])
        cell = np.floor(puv / 2e-3).astype(np.int64)
        order = np.lexsort((cell[:, 1], cell[:, 0]))
        hits = np.zeros(len(p), dtype=int)
        for s in range(0, len(p), 256):
            idx = order[s: s + 256]
            q = puv[idx]
            kk = np.where(np.all((lo <= q.max(axis=0)) & (hi >= q.min(axis=0)), axis=1))[0]
            i, k = np.nonzero(np.all((q[:, None, :] >= lo[None, kk]) & (q[:, None, :] <= hi[None, kk]), axis=2))
            i, k = idx[i], kk[k]
            A, B, C = points[tris[k, 0]], points[tris[k, 1]], points[tris[k, 2]]
            e1, e2 = B - A, C - A
            h = np.cross(d, e2)
            det = (e1 * h).sum(1)
            with np.errstate(divide="ignore", invalid="ignore"):
                f = 1.0 / det
                w = p[i] - A
                bu = f * (w * h).sum(1)
                qv = np.cross(w, e1)
                bv = f * (qv @ d)
                t = f * (e2 * qv).sum(1)
            hit = (np.abs(det) > 1e-18) & (bu >= 0) & (bv >= 0) & (bu + bv <= 1) & (t > 0)
            hits += np.bincount(i[hit], minlength=len(p))
        odd += hits % 2
    return odd >= 2


def signed_distance(p: np.ndarray, points: np.ndarray, tris: np.ndarray) -> np.ndarray:
    """Signed distance of points p to a closed mesh: exact distance (closest_points), negative inside
    (inside_by_rays)."""
    p = np.atleast_2d(np.asarray(p, dtype=float))
    d = closest_point_distance(p, points, tris)
    return np.where(inside_by_rays(p, points, tris), -d, d)


def plane_fit(p: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Area-weighted least-squares plane of points p (N, 3): (centroid, unit normal = eigenvector of the
    smallest eigenvalue of the weighted covariance, eigenvalues ascending). The normal's sign is arbitrary."""
    c = (w[:, None] * p).sum(axis=0) / w.sum()
    X = p - c
    cov = (w[:, None, None] * X[:, :, None] * X[:, None, :]).sum(axis=0) / w.sum()
    ev, vec = np.linalg.eigh(cov)
    return c, vec[:, 0], ev


def facet_angles_deg(n, sign: float) -> dict:
    """Orientation of a facet plane with unit normal n on the side ``sign`` (+1 left, -1 right), after the
    two rotations of White & Panjabi: ``inclination_from_transverse`` = angle of the plane to the transverse
    (horizontal) plane = arccos|n_z| (first rotation, about the mediolateral axis, seen in the sagittal
    plane); ``transverse_from_coronal`` = angle of the plane's horizontal trace to the coronal plane =
    atan(|n_y| / |n_x|) (second rotation, about the vertical axis), signed + when the facet faces laterally
    and - when it faces medially; ``sagittal_trace_from_horizontal`` = atan(|n_x| / |n_z|), the angle of the
    plane's trace in the sagittal plane (equal to the first for a coronal facet)."""
    n = np.asarray(n, dtype=float)
    facing = "lateral" if sign * n[1] > 0 else "medial"
    return {"inclination_from_transverse_deg": float(np.degrees(np.arccos(min(1.0, abs(n[2]))))),
            "transverse_from_coronal_deg": float(np.degrees(np.arctan2(abs(n[1]), abs(n[0])))) *
            (1.0 if facing == "lateral" else -1.0),
            "sagittal_trace_from_horizontal_deg": float(np.degrees(np.arctan2(abs(n[0]), abs(n[2])))),
            "faces": ("posterior" if n[0] < 0 else "anterior") + "-" + facing + "-" +
                     ("superior" if n[2] > 0 else "inferior")}


def facet_contact_patches(upper: tuple, lower: tuple, x_limit: float, band: float = FACET_BAND,
                          min_abs_y: float = FACET_MIN_ABS_Y) -> dict:
    """Facet centres and the lower facet normal of one joint from the contact patches of two meshes.

    ``upper`` / ``lower`` are (points, tris) of the registered neighbour vertebrae (closed, outward oriented).
    Both surfaces are sampled (derivation.geometry.sample_surface, 1 mm); a sample of one mesh belongs to its
    patch on a side if x < x_limit, sign * y >= min_abs_y and its signed distance to the OTHER mesh
    (negative inside: the coarse meshes interpenetrate at most levels) is <= max(0, d_min) + band, d_min =
    smallest signed distance of that mesh's samples in the region on that side. Facet centre = area-weighted
    patch centroid (upper: facet_inferior, lower: facet_superior). Normal = least-squares plane normal of the
    lower patch (area-weighted), signed to agree with the lower mesh's mean outward normal over the patch,
    i.e. pointing out of the lower vertebra's superior articular surface towards the upper vertebra.
    Returns per side the centres, the normal and diagnostics (counts, areas, d_min, plane fit, threshold
    slack, the patch samples)."""
    return facet_patches_from_samples(facet_region_samples(upper, lower, x_limit, min_abs_y), band)


def facet_region_samples(upper: tuple, lower: tuple, x_limit: float, min_abs_y: float = FACET_MIN_ABS_Y) -> dict:
    """Surface samples (1 mm) of both meshes in the facet region (x < x_limit, |y| >= min_abs_y, within 10 mm
    of the other mesh's bounding box) with area weights, outward normals and signed distance to the other
    mesh (see facet_contact_patches)."""
    from scipy.spatial import cKDTree

    surf = {"x_limit": x_limit}
    for who, (P, T), (Po, To) in (("upper", upper, lower), ("lower", lower, upper)):
        p, w, ti = dg.sample_surface(P, T, dg.SAMPLE_SPACING)
        keep = (p[:, 0] < x_limit) & (np.abs(p[:, 1]) >= min_abs_y)
        ref = np.vstack([Po, dg.sample_surface(Po, To, dg.SAMPLE_SPACING)[0]])
        keep[keep] = cKDTree(ref).query(p[keep], distance_upper_bound=FACET_SEARCH_RADIUS)[0] < FACET_SEARCH_RADIUS
        p, w, ti = p[keep], w[keep], ti[keep]
        _, tn, _ = dg.triangle_geometry(P, T)
        surf[who] = {"p": p, "w": w, "n": tn[ti], "sd": signed_distance(p, Po, To)}
    return surf


def facet_patches_from_samples(surf: dict, band: float = FACET_BAND) -> dict:
    """Contact patches, centres and lower normal per side from facet_region_samples (see facet_contact_patches)."""
    out = {}
    for side, sign in FACET_SIDES:
        rec = {}
        for who in ("upper", "lower"):
            s = surf[who]
            m = sign * s["p"][:, 1] > 0
            if not m.any():
                raise ValueError(f"no {who} surface samples on the {side} side in the facet region")
            dmin = float(s["sd"][m].min())
            if dmin < -(FACET_SEARCH_RADIUS - 2e-3):
                raise ValueError(f"{who} mesh {-dmin * 1e3:.1f} mm inside its neighbour on the {side} side: deeper "
                                 "overlaps could be missed (FACET_SEARCH_RADIUS)")
            m &= s["sd"] <= max(dmin, 0.0) + band
            c, n, ev = plane_fit(s["p"][m], s["w"][m])
            mean_n = (s["w"][m, None] * s["n"][m]).sum(axis=0)
            mean_n /= np.linalg.norm(mean_n)
            if n @ mean_n < 0:
                n = -n
            rec[who] = {"centre": c, "plane_normal": n, "mean_outward_normal": mean_n, "eigenvalues": ev,
                        "samples": s["p"][m], "weights": s["w"][m], "n_samples": int(m.sum()),
                        "area_m2": float(s["w"][m].sum()), "min_signed_distance_m": dmin,
                        "min_abs_y_m": float(np.abs(s["p"][m, 1]).min()),
                        "max_x_minus_limit_m": float(s["p"][m, 0].max() - surf["x_limit"])}
        out[side] = {"inferior": rec["upper"]["centre"], "superior": rec["lower"]["centre"],
                     "normal": rec["lower"]["plane_normal"], "upper": rec["upper"], "lower": rec["lower"]}
    return out


def facet_orientation_probe(normal, lower_samples: np.ndarray, upper_mesh: tuple, step: float = FACET_PROBE) -> float:
    """Mean over the lower patch samples of [sd_u(s - step n) - sd_u(s + step n)] / (2 step), sd_u = signed
    distance to the upper mesh: the rate at which the upper vertebra is approached along +n (+1: the upper
    mesh lies straight along +n, -1: straight along -n). At most ~300 of the samples are used."""
    n = np.asarray(normal, dtype=float)
    q = lower_samples[:: max(1, len(lower_samples) // 300)]  # at most ~300 samples (deterministic stride)
    sd = signed_distance(np.vstack([q - step * n, q + step * n]), *upper_mesh)
    return float(np.mean((sd[: len(q)] - sd[len(q):]) / (2 * step)))


FACET_JOINTS = list(zip(["T1"] + THORACIC + LUMBAR[:-1], THORACIC + LUMBAR))
"""Joints with facet landmarks: T1-T2 ... L4-L5 (L5-S1: the sacrum mesh has no articular processes)."""
FACET_NAMES = ["facet_superior_left", "facet_superior_right", "facet_superior_normal_left",
               "facet_superior_normal_right", "facet_inferior_left", "facet_inferior_right"]
"""Row order of the facet landmarks within a level (that of landmarks.csv)."""


def facet_x_limit(pos: dict, upper: str, lower: str) -> float:
    """x bound of the facet region of a joint: the more posterior of the upper's posterior-inferior and the
    lower's posterior-superior end-plate rim (y = 0) minus FACET_POSTERIOR_MARGIN."""
    return min(pos[(upper, "body_posterior_inferior")][0], pos[(lower, "body_posterior_superior")][0]) - \
        FACET_POSTERIOR_MARGIN


def derive_facets(meshes: dict, pos: dict) -> tuple[list, dict]:
    """Facet rows (unsymmetrised) of T2 ... L5 from the contact patches of the joints T1-T2 ... L4-L5 and the
    raw per-joint results {joint: {"patches": ..., "sensitivity": {band: ...}, "x_limit": ...}}. T1's
    inferior facets are not written (landmarks.csv has them, from derivation/geometry.py)."""
    rows, raw = [], {}
    txt = ("{mesh}: contact patch with {other} (registered meshes): area-weighted centroid of the surface samples "
           "(1 mm) with x < (more posterior end-plate rim at y = 0) - 3 mm, |y| >= 3 mm and signed distance to "
           "the {olev} mesh <= max(0, smallest on that side) + 1.5 mm")
    for up, lo in FACET_JOINTS:
        x_limit = facet_x_limit(pos, up, lo)
        surf = facet_region_samples(meshes[up], meshes[lo], x_limit)
        f = facet_patches_from_samples(surf)
        raw[f"{up}-{lo}"] = {"patches": f, "x_limit": x_limit,
                             "sensitivity": {b: facet_patches_from_samples(surf, b) for b in FACET_BAND_SENSITIVITY}}
        for side, _ in FACET_SIDES:
            rows.append((lo, f"facet_superior_{side}", f[side]["superior"],
                         txt.format(mesh=MESH_OF[lo], other=MESH_OF[up], olev=up)))
            rows.append((lo, f"facet_superior_normal_{side}", f[side]["normal"],
                         f"DIRECTION (unit vector, not a point): least-squares plane normal of the facet_superior "
                         f"patch samples, signed as the {MESH_OF[lo]} outward normal there (towards {up})"))
            if up != "T1":
                rows.append((up, f"facet_inferior_{side}", f[side]["inferior"],
                             txt.format(mesh=MESH_OF[up], other=MESH_OF[lo], olev=lo)))
    return rows, raw


def _angle_deg(a, b) -> float:
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.degrees(np.arccos(np.clip(a @ b / np.linalg.norm(a) / np.linalg.norm(b), -1.0, 1.0))))


def facet_diagnostics(raw: dict, pos: dict, cerv: dict, meshes: dict) -> dict:
    """Per joint, after symmetrisation (``pos``: symmetrised thoracolumbar + cervical landmarks): paired centre
    distance, normal angles, orientation probe, sample counts and patch areas per side (before symmetrisation),
    plane-fit quality, band sensitivity; T1-T2 with landmarks.csv's T1 facet_inferior (``cerv``) and the
    contact-patch alternative."""
    out = {}
    for joint, r in raw.items():
        up, lo = joint.split("-")
        n = pos[(lo, "facet_superior_normal_left")]
        cl = pos[(lo, "facet_superior_left")]
        cu = cerv[(up, "facet_inferior_left")] if up == "T1" else pos[(up, "facet_inferior_left")]
        rec = {"gap_m": float(np.linalg.norm(cu - cl)), "normal_dot_gap_m": float(n @ (cu - cl)),
               "angles_left": facet_angles_deg(n, 1.0), "x_limit_m": r["x_limit"], "sides": {}}
        for side, sign in FACET_SIDES:
            f = r["patches"][side]
            ns = pos[(lo, f"facet_superior_normal_{side}")]
            low, upp = f["lower"], f["upper"]
            rec["sides"][side] = {
                "n_samples_upper": upp["n_samples"], "n_samples_lower": low["n_samples"],
                "area_upper_m2": upp["area_m2"], "area_lower_m2": low["area_m2"],
                "min_signed_distance_upper_to_lower_m": upp["min_signed_distance_m"],
                "min_signed_distance_lower_to_upper_m": low["min_signed_distance_m"],
                "raw_gap_m": float(np.linalg.norm(f["inferior"] - f["superior"])),
                "plane_flatness_lower": float(low["eigenvalues"][0] / low["eigenvalues"][1]),
                "lsq_vs_mean_outward_normal_deg": _angle_deg(low["plane_normal"], low["mean_outward_normal"]),
                "lower_vs_upper_plane_deg": _angle_deg(low["plane_normal"], -upp["plane_normal"]),
                "symmetrised_vs_raw_normal_deg": _angle_deg(ns, f["normal"]),
                "upper_approach_rate_along_normal": facet_orientation_probe(ns, low["samples"], meshes[up]),
                "lower_departure_rate_along_normal": -facet_orientation_probe(ns, low["samples"], meshes[lo]),
                "min_abs_y_m": min(low["min_abs_y_m"], upp["min_abs_y_m"]),
                "max_x_minus_limit_m": max(low["max_x_minus_limit_m"], upp["max_x_minus_limit_m"]),
            }
        sens = {}
        for band, g in r["sensitivity"].items():
            sens[f"band_{band * 1e3:g}mm"] = {
                "normal_change_deg": max(_angle_deg(g[s]["normal"], r["patches"][s]["normal"]) for s, _ in FACET_SIDES),
                "centre_shift_m": max(float(np.linalg.norm(g[s][k] - r["patches"][s][k]))
                                      for s, _ in FACET_SIDES for k in ("inferior", "superior"))}
        rec["band_sensitivity"] = sens
        if up == "T1":
            f = r["patches"]
            alt = np.array([0.5 * (f["left"]["inferior"][0] + f["right"]["inferior"][0]),
                            0.5 * (abs(f["left"]["inferior"][1]) + abs(f["right"]["inferior"][1])),
                            0.5 * (f["left"]["inferior"][2] + f["right"]["inferior"][2])])
            rec["t1_facet_inferior"] = {
                "used": "landmarks.csv T1 facet_inferior_left/right (derivation/geometry.py, exposed down-facing "
                        "surface |n_z| >= 0.5 in the articular-pillar box)",
                "landmarks_csv_left_m": cerv[("T1", "facet_inferior_left")].tolist(),
                "contact_patch_left_m": alt.tolist(),
                "contact_patch_minus_landmarks_csv_m": float(np.linalg.norm(alt - cerv[("T1", "facet_inferior_left")])),
                "gap_with_contact_patch_m": float(np.linalg.norm(alt - cl)),
            }
        out[joint] = rec
    return out


def sacrum_facet_check(meshes: dict, pos: dict) -> dict:
    """Why L5-S1 has no facets: the contact-patch rule applied to L5 / sacrum.stl and the shape of the
    sacrum's top (see provenance facets.L5-S1)."""
    P, _ = meshes["sacrum"]
    x_limit = facet_x_limit(pos, "L5", "sacrum")
    f = facet_contact_patches(meshes["L5"], meshes["sacrum"], x_limit)
    ztop = P[:, 2].max()
    top = P[P[:, 2] >= ztop - 5e-4]
    return {
        "min_signed_distance_L5_to_sacrum_m": {s: f[s]["upper"]["min_signed_distance_m"] for s, _ in FACET_SIDES},
        "sacrum_top_z_m": float(ztop), "L5_lowest_z_m": float(meshes["L5"][0][:, 2].min()),
        "sacrum_top_vertices": {"count": int(len(top)), "x_range_m": [float(top[:, 0].min()), float(top[:, 0].max())],
                                "y_range_m": [float(top[:, 1].min()), float(top[:, 1].max())]},
        "rejected_patch_left": {"superior_m": f["left"]["superior"].tolist(),
                                "inferior_m": f["left"]["inferior"].tolist(),
                                "normal": f["left"]["normal"].tolist(),
                                "angles": facet_angles_deg(f["left"]["normal"], 1.0)},
    }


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
    for lev in ["T1"] + LEVELS:
        dg.mesh_inertia(*meshes[lev])  # raises unless outward oriented (the facet signed distances rely on it)
    facet_rows, facet_raw = derive_facets(meshes, {(b, n): p for b, n, p, _ in rows})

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
                    "(method of derivation/geometry.py for C1-C7, T1), about the CG; no per-vertebra source inertia")})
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
    facet_sym, _, _, _ = dg.symmetrise(facet_rows, [], [])
    facet_change = {"points_m": 0.0, "normals_deg": 0.0}
    for (b, n, p0, _), (_, _, p1, _) in zip(facet_rows, facet_sym):
        if "_normal_" in n:
            facet_change["normals_deg"] = max(facet_change["normals_deg"], _angle_deg(p0, p1))
        else:
            facet_change["points_m"] = max(facet_change["points_m"], float(np.linalg.norm(p1 - p0)))
    rows_out = [r for lev in LEVELS for r in [q for q in rows_out if q[0] == lev] +
                sorted([q for q in facet_sym if q[0] == lev], key=lambda q: FACET_NAMES.index(q[1]))]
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
            "facets": facet_diagnostics(facet_raw, allpos, cerv, meshes),
            "facet_symmetrisation_change": facet_change,
            "sacrum_facets": sacrum_facet_check(meshes, allpos),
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
    gaps = [r["gap_m"] for j, r in diag["facets"].items() if j != "T1-T2"]
    return {
        "description": "Thoracolumbar bodies (T2-T12, L1-L5, sacrum) and vertebral landmarks of spine_model in the "
                       "model frame of spine_model/model/data/landmarks.csv, registered onto its T1.",
        "generated_by": "derivation/thoracolumbar_geometry.py (deterministic; imports derivation/geometry.py)",
        "outputs": ["spine_model/model/data/thoracolumbar_bodies.csv", "spine_model/model/data/thoracolumbar_landmarks.csv",
                    "spine_model/model/data/thoracolumbar_provenance.yaml"],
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
                "use": "our T1 (via derivation/geometry.py) and a cross-check of the curve in HYOID's own pose",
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
                      "HYOID tlspine.vtp in our frame, as in derivation/geometry.py) by the least-squares similarity "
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
            "symmetry": "symmetrised with derivation.geometry.symmetrise (mid-sagittal points and CGs y = 0, Ixy = Iyz = 0); "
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
            "vertebrae": "derivation/geometry.py functions on the y = 0 section of each registered mesh: "
                         "split_anterior_posterior (body / arch loops), vertebral_body_landmarks (diagonal rim "
                         "extremes, end-plate centre = rim midpoint, posterior_wall_superior), "
                         "posterior_arch_landmarks (lamina and spinous points)",
            "sacrum": "largest y = 0 section loop of sacrum.stl: S1 anterior-superior rim max(x+z), posterior-superior "
                      "rim max(z-x), end-plate centre = midpoint. The coarse mesh's top outline runs from the dorsal "
                      "surface (no sacral canal at y = 0) to an anterior tip 2-3 cm in front of L5, so the midpoint "
                      "lies anterior of L5; endplate_superior_below_L5 = foot of the perpendicular from L5's "
                      "endplate_inferior_centre on that line (for an L5-S1 disc)",
            "facets": "contact patches of neighbouring registered meshes, T1-T2 ... L4-L5 (see facets below)",
            "not_derived": "L5 facet_inferior_* and sacrum facet_superior_* (L5-S1: sacrum.stl has no superior "
                           "articular processes, see facets.L5-S1); T1 facet_inferior_* are landmarks.csv's "
                           "(derivation/geometry.py); sacrum inferior / posterior landmarks",
        },
        "facets": facet_provenance(diag),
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
            "L5-S1 facets: the coarse sacrum mesh has no superior articular processes (facets.L5-S1).",
            "Facet orientation: the 212-vertex meshes give thoracic superior facets facing posterior-medially, not "
            "the textbook posterolateral ~20 deg to the coronal plane (facets.textbook_comparison); the paired facet "
            f"centres T2-T3 ... L4-L5 are {min(gaps) * 1e3:.1f}-{max(gaps) * 1e3:.1f} mm apart (the meshes "
            "interpenetrate at most levels); T1-T2 pairs landmarks.csv's T1 rows, "
            f"{diag['facets']['T1-T2']['gap_m'] * 1e3:.1f} mm away.",
            "No joints.csv rows (lumbar source joint centres are listed under lumbar_results, thoracic levels have "
            "none in the source).",
        ],
    }


def facet_provenance(diag: dict) -> dict:
    """The facets section of the provenance: method, thresholds and why, angle definitions, per-joint results,
    the T1 and L5-S1 special cases."""
    fd = diag["facets"]
    slack_y = min(min(r["sides"][s]["min_abs_y_m"] for s, _ in FACET_SIDES) for r in fd.values())
    slack_x = max(max(r["sides"][s]["max_x_minus_limit_m"] for s, _ in FACET_SIDES) for r in fd.values())
    keys = ("min_signed_distance_upper_to_lower_m", "min_signed_distance_lower_to_upper_m")
    deepest = min(min(r["sides"][s][k] for s, _ in FACET_SIDES for k in keys) for r in fd.values())
    per = {}
    for joint, r in fd.items():
        a = r["angles_left"]
        rec = {"gap_m": _r(r["gap_m"], 4), "normal_dot_gap_m": _r(r["normal_dot_gap_m"], 4),
               "inclination_from_transverse_deg": _r(a["inclination_from_transverse_deg"], 4),
               "transverse_from_coronal_deg": _r(a["transverse_from_coronal_deg"], 4),
               "sagittal_trace_from_horizontal_deg": _r(a["sagittal_trace_from_horizontal_deg"], 4),
               "faces": a["faces"],
               "sides": {side: _r({k: v for k, v in r["sides"][side].items()
                                   if k not in ("min_abs_y_m", "max_x_minus_limit_m")}, 4) for side, _ in FACET_SIDES},
               "band_sensitivity": _r(r["band_sensitivity"], 3)}
        if "t1_facet_inferior" in r:
            rec["t1_facet_inferior"] = _r(r["t1_facet_inferior"], 5)
        per[joint] = rec
    sac = diag["sacrum_facets"]
    joints = list(fd)
    groups = {}
    for name, sel in (("T1-T2 ... T8-T9", joints[0:8]), ("T9-T10 ... T11-T12", joints[8:11]),
                      ("T12-L1 ... L4-L5", joints[11:])):
        inc = [fd[j]["angles_left"]["inclination_from_transverse_deg"] for j in sel]
        tra = [fd[j]["angles_left"]["transverse_from_coronal_deg"] for j in sel]
        groups[name] = {"inclination_from_transverse_deg": [_r(min(inc), 3), _r(max(inc), 3)],
                        "transverse_from_coronal_deg": [_r(min(tra), 3), _r(max(tra), 3)],
                        "faces": sorted({fd[j]["angles_left"]["faces"] for j in sel})}
    t45 = {s: fd["T4-T5"]["sides"][s]["min_signed_distance_upper_to_lower_m"] for s, _ in FACET_SIDES}
    t1r = fd["T1-T2"]["t1_facet_inferior"]
    t1 = {"gap": fd["T1-T2"]["gap_m"], "alt_shift": t1r["contact_patch_minus_landmarks_csv_m"],
          "alt_gap": t1r["gap_with_contact_patch_m"]}
    return {
        "method": "for each joint T1-T2 ... L4-L5 both registered meshes are sampled (derivation.geometry.sample_surface, "
                  "1 mm) in the region x < x_limit, |y| >= 3 mm (x_limit = the more posterior of the upper's "
                  "body_posterior_inferior and the lower's body_posterior_superior x minus 3 mm); the signed distance "
                  "of each sample to the OTHER mesh is computed exactly (closest point on the triangles; negative "
                  "inside, ray-parity majority of three directions). Per side (sign of y) a mesh's contact patch = "
                  "its samples with signed distance <= max(0, d_min) + 1.5 mm, d_min = the side's smallest signed "
                  "distance (the meshes interpenetrate at most levels, d_min < 0; where they do not, the band starts "
                  "at the closest approach). facet_inferior_<side> (upper) and facet_superior_<side> (lower) = "
                  "area-weighted patch centroids; facet_superior_normal_<side> = normal of the area-weighted "
                  "least-squares plane of the lower patch, signed as the lower mesh's mean outward normal over the "
                  "patch (out of the lower's superior articular surface, towards the upper vertebra: the cervical "
                  "convention of landmarks.csv and definition.facet_definitions, whose contact axis z is this normal). "
                  "Then symmetrised (derivation.geometry.symmetrise: points mirrored, normals mirrored as directions)",
        "thresholds": {"band_m": FACET_BAND, "min_abs_y_m": FACET_MIN_ABS_Y,
                       "posterior_margin_m": FACET_POSTERIOR_MARGIN,
                       "search_radius_m": FACET_SEARCH_RADIUS, "sampling_m": dg.SAMPLE_SPACING,
                       "orientation_probe_step_m": FACET_PROBE},
        "threshold_choice": {
            "band": "1.5 mm, the band of derivation.geometry.facets_by_contact (C1-C2). The data offer no natural value: "
                    "the patch area grows about linearly with the band from 0.5 to 4 mm at every level (the coarse "
                    "meshes meet at shallow angles; found in a sweep, not recomputed here); band_sensitivity gives "
                    "the change of normals and centres for 1.0 and 2.0 mm",
            "min_abs_y": "3 mm only splits left / right: the smallest |y| of any patch sample is "
                         f"{slack_y * 1e3:.1f} mm "
                         "(no mid-line contact of laminae or spinous processes within the band)",
            "posterior_margin": "3 mm: without it the end-plate (disc) contacts of T1-T2, T6-T7, T9-T10, T10-T11 "
                                "enter the band, reaching at most 1.1 mm behind the rim (T7 at T6-T7; found with "
                                "the x bound removed, not recomputed here); the facet "
                                f"patches end at least {-slack_x * 1e3:.1f} mm behind x_limit, i.e. "
                                f"{-slack_x * 1e3 + FACET_POSTERIOR_MARGIN * 1e3:.1f} mm behind the rim",
            "search_radius": "8 mm: samples farther from the other mesh are not evaluated (taken as outside; the "
                             "derivation raises if an evaluated sample is more than 6 mm inside; deepest "
                             f"{-deepest * 1e3:.1f} mm)",
        },
        "angle_definitions": "from the left normal n (right = mirror image): inclination_from_transverse = "
                             "arccos|n_z| (angle of the facet plane to the transverse plane; White & Panjabi's first "
                             "rotation, about the mediolateral axis); transverse_from_coronal = atan(|n_y| / |n_x|) "
                             "(angle of the plane's horizontal trace to the coronal plane, White & Panjabi's second "
                             "rotation), + when the superior facet faces laterally, - medially; "
                             "sagittal_trace_from_horizontal = atan(|n_x| / |n_z|) (trace in the sagittal plane); "
                             "faces = signs of n_x, n_y (lateral / medial), n_z",
        "textbook_comparison": {
            "textbook": "commonly cited values (White & Panjabi, Clinical Biomechanics of the Spine; given in the "
                        "task, no source in shared/): thoracic about 60 deg to the transverse and 20 deg to the "
                        "coronal plane, superior facets facing posteriorly, slightly superiorly and laterally; lumbar "
                        "about 90 deg to the transverse and 45 deg to the coronal plane, superior facets facing "
                        "medially and posteriorly",
            "this_model": groups,
            "reading": "every superior facet here faces posteriorly, MEDIALLY and superiorly. T1-T2 ... T8-T9: less "
                       "steep than 60 deg and turned "
                       f"{-groups['T1-T2 ... T8-T9']['transverse_from_coronal_deg'][1]:.0f}-"
                       f"{-groups['T1-T2 ... T8-T9']['transverse_from_coronal_deg'][0]:.0f} deg from the coronal "
                       "plane with the opposite (medial) sense (in the 212-vertex meshes the upper's inferior "
                       "processes sit posteromedial of the lower's superior ones, not behind them); T9-T10 ... "
                       "T11-T12 are already lumbar-like (an early thoracolumbar transition). T12-L1 ... L4-L5: "
                       "medial-facing as in anatomy, less steep than vertical and more sagittal than 45 deg",
        },
        "T1-T2": "T1's facet_inferior_* are landmarks.csv's (derivation/geometry.py: exposed down-facing surface in the "
                 f"articular-pillar box) and are not rewritten here; they lie {t1['gap'] * 1e3:.1f} mm from T2's "
                 "superior facets (the cervical C2-C3 ... C7-T1 pairs of geometry_provenance.yaml are 8-13 mm "
                 f"apart). T1's contact patch with T2 (per_joint.T1-T2.t1_facet_inferior) lies "
                 f"{t1['alt_shift'] * 1e3:.1f} mm from landmarks.csv's T1 facet_inferior_left and "
                 f"{t1['alt_gap'] * 1e3:.1f} mm from T2's facet_superior_left",
        "L5-S1": {"result": "not derived: sacrum.stl (192 vertices) has no superior articular processes; its top is "
                            "one transverse ridge and L5's inferior articular processes do not come within "
                            f"{min(sac['min_signed_distance_L5_to_sacrum_m'].values()) * 1e3:.1f} mm of it; the "
                            "contact-patch rule would put the 'facet' on the block's top (rejected_patch_left)",
                  **_r(sac, 5)},
        "symmetrisation_change": {"points_m": _r(diag["facet_symmetrisation_change"]["points_m"], 4),
                                  "normals_deg": _r(diag["facet_symmetrisation_change"]["normals_deg"], 4),
                                  "note": "the T1-T5 meshes are not mirror images (e.g. T4-T5 d_min left / right "
                                          f"{t45['left'] * 1e3:.2f} / {t45['right'] * 1e3:.2f} mm); from T5-T6 down "
                                          "both sides agree"},
        "orientation_checks": "sides.<side>.lower_departure_rate_along_normal and upper_approach_rate_along_normal: "
                              "mean over the lower patch samples of the change of the signed distance to the lower "
                              "(resp. minus that to the upper) mesh per unit step along the symmetrised normal "
                              "(+-2 mm); both > 0: n leaves the lower vertebra and approaches the upper one. "
                              "normal_dot_gap_m = n . (upper facet centre - lower facet centre), slightly negative "
                              "where the meshes interpenetrate deeply (the upper patch then lies inside the lower)",
        "per_joint": per,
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
    print("facets (left; angles of the lower superior facet): gap [mm], n.gap [mm], inclination from transverse, "
          "from coronal (- medial) [deg], samples upper/lower, d_min [mm]")
    for joint, r in res["diag"]["facets"].items():
        a, s = r["angles_left"], r["sides"]["left"]
        print(f"  {joint:8s} {r['gap_m'] * 1e3:5.2f} {r['normal_dot_gap_m'] * 1e3:6.2f} "
              f"{a['inclination_from_transverse_deg']:6.1f} {a['transverse_from_coronal_deg']:6.1f}  "
              f"{s['n_samples_upper']:4d}/{s['n_samples_lower']:4d} "
              f"{s['min_signed_distance_upper_to_lower_m'] * 1e3:6.2f}")
    print("  L5-S1: none (sacrum.stl has no superior articular processes)")


def main(argv=None) -> int:
    return run(__doc__, derive, write_outputs, print_summary, argv, figure=figure)


if __name__ == "__main__":
    sys.exit(main())
