#!/usr/bin/env python
"""Derive spine_model body inertial data, vertebral landmarks and joint centres from OpenSim HYOID 1.2.

Usage::

    python -m derivation.geometry [--shared PATH] [--out DIR] [--quiet]

(default ``--shared <repo>/../shared``, ``--out <repo>/spine_model/model/data``). Writes ``bodies.csv``,
``landmarks.csv``, ``joints.csv`` and ``geometry_provenance.yaml``. Deterministic: lengths are rounded
to 1e-7 m, masses to 1e-9 kg, inertias to 1e-12 kg m^2, so a rerun is byte-identical.

Inputs (read-only): ``shared/reference_sources/opensim_HYOID_Mortensen2018_neck/`` - the .osim model
and its ``Geometry/*.vtp`` meshes (VTK XML PolyData; ascii and base64/zlib binary arrays are read).

Frames
------
OpenSim ground: x anterior, y superior, z right. Ours: x anterior, y left, z superior,
``ours = (x_os, -z_os, y_os)``. Body frames in the default pose are composed from the CustomJoint
parent/child offset frames ground -> spine -> cerv7 -> ... -> cerv1 -> skull, with the SpatialTransform
evaluated at the coordinate default values (rotations of at most ~3e-6 rad; effect < 1e-6 m, but
included). Origin: centre of the T1 superior end plate (T1 ``endplate_superior_centre`` = 0).
The mid-sagittal plane is y = 0 (OpenSim z = 0), which holds every HYOID joint centre and mass centre.

Bodies
------
* C0 = HYOID ``skull`` (4.3 kg, HYOID mass_center and inertia rotated into our axes; the ``jaw`` body has
  0 kg in HYOID).
* C1-C7 = ``cerv1``..``cerv7``: HYOID mass and mass_center. HYOID's inertias are placeholders
  (0.02/0.08/0.02 kg m^2), so the inertia is that of the mesh as a closed uniform-density solid
  (divergence theorem over the fan-triangulated polygons; closedness and consistent orientation are
  checked) scaled to the HYOID mass, about the mesh centroid, in global axes. The mesh centroid vs.
  HYOID CG difference is printed and stored in the provenance file.
* T1: not a HYOID body (part of the 70 kg ``spine``). tlspine.vtp is a set of separate closed shells;
  T1 is the vertex-connected component with the highest centroid. Mass = its volume x the mean
  density of C3-C7 (HYOID mass / mesh volume); CG = centroid; inertia from the mesh.

Landmarks (meshes are coarse: about 140 vertices per cervical vertebra)
---------------------------------------------------------------------
* Mid-sagittal points come from the exact section of the mesh with the plane y = 0 (closed loops):
  for C2-T1 the anterior loop is the vertebral body, the posterior loop the lamina + spinous process.
  Body rims = section vertices extreme in the diagonal directions (anterior-superior max(x+z),
  anterior-inferior max(x-z), posterior-superior max(z-x), posterior-inferior max(-x-z)); end-plate
  centre = midpoint of the two rims of that end plate. C2 has no superior end plate in the mesh
  (its section runs straight from the anterior-inferior rim to the dens): superior rims and
  end plate are omitted, ``dens_tip`` = highest section vertex.
  lamina_superior = anterior-superior vertex max(x+z) of the arch section; lamina_inferior = lowest
  point of the arch section on the vertical line 20 % of the arch length behind its front;
  spinous_tip = most posterior arch vertex; spinous_superior / _inferior = upper / lower border of the
  arch section on the perpendicular to the axis (lamina midpoint -> tip) through its midpoint.
* Facets C2 (inferior), C3-C7, T1: area-weighted centroid of the surface (1 mm samples) that faces up
  (superior, n_z >= 0.5) or down (inferior, n_z <= -0.5) and is exposed (a vertical ray in that
  direction leaves the mesh) inside the articular-pillar box x in [arch front - 4 mm, posterior-
  inferior rim + 3 mm], |y| >= 10 mm.
* C1 inferior / C2 superior facets (the meshes touch): contact patch = samples with |y| >= 7 mm within
  1.5 mm of the minimum distance to the other mesh. C1 superior: exposed up-facing surface of the
  lateral mass (x between the inner faces of the arches, 8 mm <= |y| <= 25 mm). C1 arches: area
  centroids of their mid-sagittal sections; posterior tubercle: most posterior vertex.
* C0: occipital condyle = mean of the skull vertices within 1.5 mm of the lowest skull vertex within
  8 mm (horizontally) of the C1 superior facet centre; centre = midpoint. The skull mesh closes the
  foramen magnum with a lid of long triangles: basion / opisthion = anterior / posterior end of its
  mid-sagittal chord (longest segment of the skull section above the C1 ring).
* Symmetrisation (function symmetrise): left/right landmark pairs are averaged to exact mirror images, mid-sagittal points, CGs and joint centres get y = 0 and Ixy, Iyz = 0 (the meshes mirror within about 0.5 mm; the largest change is recorded in the provenance).

Joints: HYOID CustomJoint child-frame origins (aux1jnt = C0-C1, aux2jnt = C1-C2, aux3..aux7jnt =
C2-C3..C6-C7, auxt1jnt = C7-T1) in the default pose.
"""
from __future__ import annotations

import base64
import hashlib
import sys
import xml.etree.ElementTree as ET
import zlib
from pathlib import Path

import numpy as np

from derivation.common import run

HYOID_REL = "reference_sources/opensim_HYOID_Mortensen2018_neck"
OSIM_NAME = "HYOID_1.2_ScaledStrenght_UpdatedInertia.osim"

#: OpenSim (x anterior, y superior, z right) -> ours (x anterior, y left, z superior):
#: ours = (x_os, -z_os, y_os) = OS_TO_OURS @ p_os  (a proper rotation, det = +1).
OS_TO_OURS = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])

# ----------------------------------------------------------------------------------------------
# VTP reading
# ----------------------------------------------------------------------------------------------
_VTK_DTYPES = {
    "Int8": "i1", "UInt8": "u1", "Int16": "i2", "UInt16": "u2", "Int32": "i4", "UInt32": "u4",
    "Int64": "i8", "UInt64": "u8", "Float32": "f4", "Float64": "f8",
}


def _b64_split(b64: str, hlen_bytes: int, expected: int) -> tuple[bytes, bytes]:
    """Return (header, payload) bytes of a base64 inline VTK array.

    VTK encodes header and payload either in one base64 stream or as two separately padded
    streams (the writer does the latter for compressed data); accept both.
    """
    hchars = 4 * ((hlen_bytes + 2) // 3)
    if len(b64) > hchars:
        try:
            head = base64.b64decode(b64[:hchars])[:hlen_bytes]
            body = base64.b64decode(b64[hchars:])
            if len(body) == expected:
                return head, body
        except ValueError:
            pass
    raw = base64.b64decode(b64)
    return raw[:hlen_bytes], raw[hlen_bytes: hlen_bytes + expected]


def _decode_data_array(da: ET.Element, byte_order: str, header_type: str, compressed: bool) -> np.ndarray:
    """Decode one VTK XML ``DataArray``.

    ``format="ascii"``: whitespace-separated numbers. ``format="binary"``: base64 of
    [header][payload]; uncompressed header = payload byte count, zlib header =
    [nblocks, blocksize, last_blocksize, csize_1 .. csize_n] followed by the compressed blocks.
    ``format="appended"`` is not supported (raises).
    """
    fmt = da.get("format", "ascii")
    end = "<" if byte_order == "LittleEndian" else ">"
    dtype = np.dtype(_VTK_DTYPES[da.get("type")]).newbyteorder(end)
    text = da.text or ""
    if fmt == "ascii":
        return np.array(text.split(), dtype=float if dtype.kind == "f" else np.int64)
    if fmt != "binary":
        raise NotImplementedError(f"VTK DataArray format {fmt!r} is not supported")
    hdt = np.dtype(_VTK_DTYPES[header_type]).newbyteorder(end)
    b64 = "".join(text.split())
    first = base64.b64decode(b64[: 4 * ((hdt.itemsize + 2) // 3)])
    n0 = int(np.frombuffer(first[: hdt.itemsize], dtype=hdt)[0])
    if not compressed:
        _, body = _b64_split(b64, hdt.itemsize, n0)
        return np.frombuffer(body, dtype=dtype).astype(dtype.newbyteorder("="))
    hlen = (3 + n0) * hdt.itemsize
    # the header is needed to know the payload size: decode enough characters of it
    try:
        head = base64.b64decode(b64[: 4 * ((hlen + 2) // 3)])[:hlen]
    except ValueError:
        head = base64.b64decode(b64)[:hlen]
    csizes = np.frombuffer(head, dtype=hdt)[3:].astype(int)
    _, body = _b64_split(b64, hlen, int(csizes.sum()))
    out, pos = [], 0
    for cs in csizes:
        out.append(zlib.decompress(body[pos: pos + cs]))
        pos += cs
    return np.frombuffer(b"".join(out), dtype=dtype).astype(dtype.newbyteorder("="))


def read_vtp(path: Path) -> dict:
    """Read a VTK XML PolyData file.

    Returns ``{"points": (N, 3) float array, "polys": list of index arrays,
    "strips": list of index arrays}`` (the first ``Piece`` only; HYOID meshes have one).
    Supports ``format="ascii"`` and ``format="binary"`` (base64, optionally
    ``vtkZLibDataCompressor``-compressed) data arrays, UInt32/UInt64 headers.
    """
    root = ET.parse(path).getroot()
    if root.get("type") != "PolyData":
        raise ValueError(f"{path}: not a PolyData VTK file")
    byte_order = root.get("byte_order", "LittleEndian")
    header_type = root.get("header_type", "UInt32")
    compressed = root.get("compressor") is not None
    pieces = root.findall("PolyData/Piece")
    if len(pieces) != 1:
        raise ValueError(f"{path}: expected one Piece, found {len(pieces)}")
    piece = pieces[0]

    def arr(elem):
        return _decode_data_array(elem, byte_order, header_type, compressed)

    npts = int(piece.get("NumberOfPoints"))
    points = arr(piece.find("Points/DataArray")).astype(float).reshape(-1, 3)
    if len(points) != npts:
        raise ValueError(f"{path}: {len(points)} points, header says {npts}")
    cells = {}
    for kind in ("Verts", "Lines", "Strips", "Polys"):
        n = int(piece.get(f"NumberOf{kind}", "0"))
        node = piece.find(kind)
        if n == 0 or node is None:
            cells[kind] = []
            continue
        conn = arr(node.find("DataArray[@Name='connectivity']")).astype(int)
        offs = arr(node.find("DataArray[@Name='offsets']")).astype(int)
        if len(offs) != n or offs[-1] != len(conn):
            raise ValueError(f"{path}: inconsistent {kind} offsets")
        cells[kind] = np.split(conn, offs[:-1])
    return {"points": points, "polys": cells["Polys"], "strips": cells["Strips"]}


# ----------------------------------------------------------------------------------------------
# Mesh topology and mass properties
# ----------------------------------------------------------------------------------------------
def triangulate(mesh: dict) -> np.ndarray:
    """Triangles (M, 3) from the mesh polygons (fan from the first vertex, orientation kept)
    and triangle strips (alternating winding, degenerate triangles dropped)."""
    tris = []
    for poly in mesh["polys"]:
        for k in range(1, len(poly) - 1):
            tris.append((poly[0], poly[k], poly[k + 1]))
    for strip in mesh["strips"]:
        for k in range(len(strip) - 2):
            a, b, c = strip[k], strip[k + 1], strip[k + 2]
            if k % 2:
                a, b = b, a
            if len({a, b, c}) == 3:
                tris.append((a, b, c))
    return np.asarray(tris, dtype=int).reshape(-1, 3)


def check_closed(tris: np.ndarray) -> dict:
    """Topology check of a triangle soup.

    Returns the numbers of undirected edges, boundary/non-manifold edges (used != 2 times)
    and orientation defects (directed edge not used exactly once with its reverse used once).
    A closed, consistently oriented surface has zero of both.
    """
    e = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    und, und_count = np.unique(np.sort(e, axis=1), axis=0, return_counts=True)
    dir_edges, dir_count = np.unique(e, axis=0, return_counts=True)
    dset = {tuple(x): c for x, c in zip(dir_edges.tolist(), dir_count.tolist())}
    bad_dir = sum(1 for (u, v), c in dset.items() if c != 1 or dset.get((v, u), 0) != 1)
    return {"edges": int(len(und)), "open_or_nonmanifold_edges": int((und_count != 2).sum()),
            "orientation_defects": int(bad_dir)}


def connected_components(n_points: int, tris: np.ndarray) -> np.ndarray:
    """Label (n_points,) of the vertex-connected components of a triangle mesh."""
    parent = np.arange(n_points)

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for a, b, c in tris:
        for u, v in ((a, b), (b, c)):
            ru, rv = find(u), find(v)
            if ru != rv:
                parent[max(ru, rv)] = min(ru, rv)
    roots = np.array([find(i) for i in range(n_points)])
    _, labels = np.unique(roots, return_inverse=True)
    return labels


def mesh_inertia(points: np.ndarray, tris: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    """Volume, centroid and inertia tensor (about the centroid, unit density) of the solid
    bounded by a closed, outward-oriented triangle surface.

    Divergence theorem: the solid is the signed sum of tetrahedra (origin, a, b, c). For a
    tetrahedron with edge matrix A = [a b c] the second-moment (covariance) matrix about the
    origin is det(A) A C0 A^T with C0 = (1/120) [[2,1,1],[1,2,1],[1,1,2]]. The inertia about the
    centroid is I = tr(C) 1 - C with C the covariance shifted to the centroid.
    """
    a, b, c = (points[tris[:, k]] for k in range(3))
    # shift to a reference point near the body to limit round-off
    ref = points.mean(axis=0)
    a, b, c = a - ref, b - ref, c - ref
    det = np.einsum("ij,ij->i", a, np.cross(b, c))
    vol = det.sum() / 6.0
    if vol <= 0:
        raise ValueError("mesh volume not positive: surface not outward oriented / not closed")
    centroid_rel = (det[:, None] * (a + b + c)).sum(axis=0) / 24.0 / vol
    A = np.stack([a, b, c], axis=2)  # (M, 3, 3), columns a, b, c
    C0 = (np.ones((3, 3)) + np.eye(3)) / 120.0
    cov = np.einsum("m,mij,jk,mlk->il", det, A, C0, A)
    cov_c = cov - vol * np.outer(centroid_rel, centroid_rel)
    inertia = np.trace(cov_c) * np.eye(3) - cov_c
    return float(vol), centroid_rel + ref, inertia


# ----------------------------------------------------------------------------------------------
# OpenSim model: bodies, joints, default-pose transforms
# ----------------------------------------------------------------------------------------------
def _vec(text: str) -> np.ndarray:
    """Whitespace-separated numbers of an XML element text as a float array."""
    return np.array(text.split(), dtype=float)


def rot_body_xyz(angles: np.ndarray) -> np.ndarray:
    """Rotation matrix of an OpenSim ``orientation`` (frame-fixed = body-fixed X-Y-Z sequence)."""
    return axis_rotation([1, 0, 0], angles[0]) @ axis_rotation([0, 1, 0], angles[1]) @ \
        axis_rotation([0, 0, 1], angles[2])


def axis_rotation(axis, angle: float) -> np.ndarray:
    """Rotation matrix for ``angle`` (rad) about the unit vector ``axis`` (Rodrigues)."""
    k = np.asarray(axis, dtype=float)
    k = k / np.linalg.norm(k)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def homogeneous(R: np.ndarray, t) -> np.ndarray:
    """4x4 homogeneous transform from rotation ``R`` and translation ``t``."""
    X = np.eye(4)
    X[:3, :3] = R
    X[:3, 3] = t
    return X


def eval_osim_function(fn: ET.Element, x: float) -> float:
    """Evaluate the OpenSim functions used by HYOID's SpatialTransforms at ``x``.

    Supported: ``Constant``, ``LinearFunction`` (slope, intercept), ``SimmSpline`` with two
    knots (a straight line), ``MultiplierFunction`` (scale * inner function). Anything else
    raises, so a changed model cannot be silently mis-evaluated.
    """
    tag = fn.tag
    if tag == "Constant":
        return float(fn.findtext("value"))
    if tag == "LinearFunction":
        m, c = _vec(fn.findtext("coefficients"))
        return float(m * x + c)
    if tag == "SimmSpline":
        xs, ys = _vec(fn.findtext("x")), _vec(fn.findtext("y"))
        if len(xs) != 2:
            raise NotImplementedError("SimmSpline with more than two knots")
        return float(ys[0] + (ys[1] - ys[0]) * (x - xs[0]) / (xs[1] - xs[0]))
    if tag == "MultiplierFunction":
        inner = [c for c in fn.find("function") if isinstance(c.tag, str)][0]
        return float(fn.findtext("scale")) * eval_osim_function(inner, x)
    raise NotImplementedError(f"OpenSim function {tag}")


def parse_osim(path: Path) -> dict:
    """Parse bodies and joints of an OpenSim 4 model file (standard-library XML).

    Returns ``{"bodies": {name: {mass, mass_center, inertia (3x3), meshes}},
    "joints": [ {name, type, parent, child, X_parent_offset, X_child_offset, coords, axes} ],
    "coord_defaults": {name: value}}`` with lengths in m, angles in rad, OpenSim axes.
    """
    model = ET.parse(path).getroot().find("Model")
    bodies = {}
    for b in model.find("BodySet/objects"):
        Ixx, Iyy, Izz, Ixy, Ixz, Iyz = _vec(b.findtext("inertia"))
        bodies[b.get("name")] = {
            "mass": float(b.findtext("mass")),
            "mass_center": _vec(b.findtext("mass_center")),
            "inertia": np.array([[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]),
            "meshes": [m.findtext("mesh_file") for m in b.iter("Mesh")],
        }
    joints, defaults = [], {}
    for j in model.find("JointSet/objects"):
        frames = {}
        for f in j.findall("frames/PhysicalOffsetFrame"):
            frames[f.get("name")] = {
                "body": f.findtext("socket_parent").rsplit("/", 1)[-1],
                "X": homogeneous(rot_body_xyz(_vec(f.findtext("orientation"))),
                                 _vec(f.findtext("translation"))),
            }
        pf, cf = frames[j.findtext("socket_parent_frame")], frames[j.findtext("socket_child_frame")]
        coords = {}
        for c in j.findall("coordinates/Coordinate"):
            coords[c.get("name")] = float(c.findtext("default_value"))
        defaults.update(coords)
        axes = []
        st = j.find("SpatialTransform")
        if st is not None:
            for ta in st.findall("TransformAxis"):
                fn = [c for c in ta if c.tag not in ("coordinates", "axis") and isinstance(c.tag, str)]
                axes.append({"name": ta.get("name"), "coord": (ta.findtext("coordinates") or "").strip(),
                             "axis": _vec(ta.findtext("axis")), "function": fn[0] if fn else None})
        joints.append({"name": j.get("name"), "type": j.tag, "parent": pf["body"], "child": cf["body"],
                       "X_parent_offset": pf["X"], "X_child_offset": cf["X"], "coords": coords, "axes": axes})
    return {"bodies": bodies, "joints": joints, "coord_defaults": defaults}


def spatial_transform(joint: dict, q: dict) -> np.ndarray:
    """Transform of a joint's child frame in its parent frame at coordinate values ``q``.

    OpenSim CustomJoint: the three rotation axes (fixed in the parent offset frame for the first,
    then in the successively rotated frames) are applied in order, followed by the
    translations along the three translation axes expressed in the parent offset frame.
    Weld joints return the identity.
    """
    if joint["type"] == "WeldJoint":
        return np.eye(4)
    if joint["type"] != "CustomJoint":
        raise NotImplementedError(joint["type"])
    R, t = np.eye(3), np.zeros(3)
    for ax in joint["axes"]:
        fn = ax["function"]
        if fn is None:
            continue
        x = q[ax["coord"]] if ax["coord"] else 0.0
        val = eval_osim_function(fn, x)
        if ax["name"].startswith("rotation"):
            R = R @ axis_rotation(ax["axis"], val)
        else:
            t = t + val * ax["axis"] / np.linalg.norm(ax["axis"])
    return homogeneous(R, t)


def body_global_transforms(model: dict, q: dict | None = None) -> tuple[dict, dict]:
    """Body frames in OpenSim ground for coordinate values ``q`` (default values if None).

    Composes X_G_child = X_G_parent . X_parent_offset . X_joint(q) . inv(X_child_offset) down
    the joint tree from ground. Returns ``(body_X, joint_X)``: 4x4 transforms of each body frame
    and of each joint's child offset frame (the joint centre) in ground.
    """
    q = dict(model["coord_defaults"]) if q is None else q
    body_X = {"ground": np.eye(4)}
    joint_X = {}
    pending = list(model["joints"])
    while pending:
        progressed = False
        for j in list(pending):
            if j["parent"] in body_X:
                Xc = body_X[j["parent"]] @ j["X_parent_offset"] @ spatial_transform(j, q)
                joint_X[j["name"]] = Xc
                body_X[j["child"]] = Xc @ np.linalg.inv(j["X_child_offset"])
                pending.remove(j)
                progressed = True
        if not progressed:
            raise ValueError("joint tree not connected to ground")
    return body_X, joint_X


def plane_section(points: np.ndarray, tris: np.ndarray, axis: int, value: float) -> list[tuple[np.ndarray, bool]]:
    """Section contours of a triangle mesh with the plane ``p[axis] = value``.

    Vertices with ``p[axis] >= value`` count as above the plane (so vertices lying exactly on it
    are handled consistently). Each crossing edge gives one point (linear interpolation); the
    segments of neighbouring triangles share these points and are chained. Returns a list of
    ``(polyline (K, 3), closed)``; a closed mesh gives only closed loops, an open one (skull) may
    also give open chains, which start at a boundary edge.
    """
    s = points[:, axis] >= value
    d = points[:, axis] - value
    links: dict[tuple, list] = {}
    for tri in tris:
        above = s[tri]
        if above.all() or (~above).all():
            continue
        crossing = []
        for k in range(3):
            u, v = int(tri[k]), int(tri[(k + 1) % 3])
            if s[u] != s[v]:
                crossing.append((min(u, v), max(u, v)))
        e1, e2 = crossing
        links.setdefault(e1, []).append(e2)
        links.setdefault(e2, []).append(e1)

    def point(e):
        u, v = e
        w = d[u] / (d[u] - d[v])
        return points[u] + w * (points[v] - points[u])

    used: set[frozenset] = set()  # segments already walked

    def walk(start):
        chain, cur = [start], start
        while True:
            nxt = [e for e in links[cur] if frozenset((cur, e)) not in used]
            if not nxt:
                return chain, False
            used.add(frozenset((cur, nxt[0])))
            if nxt[0] == start:
                return chain, True
            chain.append(nxt[0])
            cur = nxt[0]

    out = []
    ends = sorted(e for e, l in links.items() if len(l) == 1)
    for start in ends + sorted(links):
        while any(frozenset((start, e)) not in used for e in links[start]):
            chain, closed = walk(start)
            pts = np.array([point(e) for e in chain])
            # vertices lying on the plane produce repeated points: drop consecutive duplicates
            keep = np.ones(len(pts), dtype=bool)
            keep[1:] = np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-12
            pts = pts[keep]
            if closed and len(pts) > 1 and np.linalg.norm(pts[0] - pts[-1]) <= 1e-12:
                pts = pts[:-1]
            out.append((pts, closed))
    return out


def sample_surface(points: np.ndarray, tris: np.ndarray, spacing: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Deterministic, roughly uniform surface samples of a triangle mesh.

    Each triangle is split into n^2 congruent sub-triangles, n = ceil(longest edge / spacing);
    returns the sub-triangle centroids (S, 3), their areas (S,) and source triangle indices (S,).
    """
    out_p, out_w, out_t = [], [], []
    P = points[tris]
    edges = np.stack([P[:, 1] - P[:, 0], P[:, 2] - P[:, 1], P[:, 0] - P[:, 2]], axis=1)
    nsub = np.maximum(1, np.ceil(np.linalg.norm(edges, axis=2).max(axis=1) / spacing).astype(int))
    area = 0.5 * np.linalg.norm(np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]), axis=1)
    bary_cache = {}
    for n in np.unique(nsub):
        if n not in bary_cache:
            bc = []
            for i in range(n):
                for j in range(n - i):
                    bc.append(((i + 1 / 3) / n, (j + 1 / 3) / n))  # upward sub-triangles
                    if i + j < n - 1:
                        bc.append(((i + 2 / 3) / n, (j + 2 / 3) / n))  # downward sub-triangles
            bary_cache[n] = np.array(bc)
        bc = bary_cache[n]
        sel = nsub == n
        a, b, c = P[sel, 0], P[sel, 1], P[sel, 2]
        pts = a[:, None, :] + bc[None, :, 0:1] * (b - a)[:, None, :] + bc[None, :, 1:2] * (c - a)[:, None, :]
        out_p.append(pts.reshape(-1, 3))
        out_w.append(np.repeat(area[sel] / n ** 2, len(bc)))
        out_t.append(np.repeat(np.where(sel)[0], len(bc)))
    return np.concatenate(out_p), np.concatenate(out_w), np.concatenate(out_t)


# ----------------------------------------------------------------------------------------------
# Landmark finders (all in our axes: x anterior, y left, z superior; mid-sagittal plane y = 0)
# ----------------------------------------------------------------------------------------------
def midsagittal_loops(points: np.ndarray, tris: np.ndarray) -> list[np.ndarray]:
    """Closed contours (K, 3) of the mesh section with the model's mid-sagittal plane y = 0."""
    return [loop for loop, closed in plane_section(points, tris, 1, 0.0) if closed and len(loop) >= 3]


def split_anterior_posterior(loops: list[np.ndarray], what: str) -> tuple[np.ndarray, np.ndarray]:
    """Of exactly two mid-sagittal loops return (anterior one, posterior one), i.e. vertebral body
    (or C1 anterior arch) and posterior arch (lamina + spinous process)."""
    if len(loops) != 2:
        raise ValueError(f"{what}: expected 2 mid-sagittal section loops, found {len(loops)}")
    a, b = sorted(loops, key=lambda L: -L[:, 0].max())
    if not a[:, 0].min() > b[:, 0].max():
        raise ValueError(f"{what}: mid-sagittal loops overlap in x")
    return a, b


def extreme_point(loop: np.ndarray, dx: float, dz: float) -> np.ndarray:
    """Section vertex maximising dx*x + dz*z (first one on ties)."""
    return loop[int(np.argmax(loop[:, 0] * dx + loop[:, 2] * dz))].copy()


def line_loop_intersections(loop: np.ndarray, p0: np.ndarray, u: np.ndarray) -> list[tuple[float, np.ndarray]]:
    """Intersections of the sagittal line p0 + s*u (x-z plane, y kept at loop value) with the
    edges of a closed section loop; returns sorted (s, point) pairs."""
    out = []
    n = np.array([-u[2], u[0]])  # normal of the line in (x, z)
    for i in range(len(loop)):
        a, b = loop[i], loop[(i + 1) % len(loop)]
        da = (a[0] - p0[0]) * n[0] + (a[2] - p0[2]) * n[1]
        db = (b[0] - p0[0]) * n[0] + (b[2] - p0[2]) * n[1]
        if (da >= 0) != (db >= 0):
            w = da / (da - db)
            p = a + w * (b - a)
            s = (p[0] - p0[0]) * u[0] + (p[2] - p0[2]) * u[2]
            out.append((float(s), p))
    return sorted(out, key=lambda t: t[0])


def polygon_centroid_xz(loop: np.ndarray) -> np.ndarray:
    """Area centroid of a closed section polygon (shoelace in the x-z plane; y = mean y)."""
    x, z = loop[:, 0], loop[:, 2]
    x1, z1 = np.roll(x, -1), np.roll(z, -1)
    cr = x * z1 - x1 * z
    A = cr.sum() / 2.0
    return np.array([((x + x1) * cr).sum() / (6 * A), loop[:, 1].mean(), ((z + z1) * cr).sum() / (6 * A)])


def vertebral_body_landmarks(body: np.ndarray, is_c2: bool) -> dict:
    """Rim points and end-plate centres from the mid-sagittal section of the vertebral body.

    Corners are the section vertices extreme in the diagonal directions of the x-z plane:
    anterior-superior max(x+z), anterior-inferior max(x-z), posterior-superior max(z-x),
    posterior-inferior max(-x-z). End-plate centre = midpoint of the anterior and posterior rim
    points of that end plate. C2: the section runs straight from the anterior-inferior rim to the
    dens tip, so there is no superior end plate; the dens tip is the highest section vertex.
    """
    lm = {}
    lm["body_anterior_inferior"] = (extreme_point(body, 1, -1),
                                    "mid-sagittal section (y=0) of the body: vertex max(x-z)")
    lm["body_posterior_inferior"] = (extreme_point(body, -1, -1),
                                     "mid-sagittal section (y=0) of the body: vertex max(-x-z)")
    lm["endplate_inferior_centre"] = (0.5 * (lm["body_anterior_inferior"][0] + lm["body_posterior_inferior"][0]),
                                      "midpoint of body_anterior_inferior and body_posterior_inferior")
    if is_c2:
        lm["dens_tip"] = (extreme_point(body, 0, 1), "highest vertex of the C2 body+dens mid-sagittal section")
    else:
        lm["body_anterior_superior"] = (extreme_point(body, 1, 1),
                                        "mid-sagittal section (y=0) of the body: vertex max(x+z)")
        lm["body_posterior_superior"] = (extreme_point(body, -1, 1),
                                         "mid-sagittal section (y=0) of the body: vertex max(z-x)")
        lm["endplate_superior_centre"] = (0.5 * (lm["body_anterior_superior"][0] + lm["body_posterior_superior"][0]),
                                          "midpoint of body_anterior_superior and body_posterior_superior")
        # the coarse meshes truncate the posterior-superior corner (superior end plates 12-13 mm deep
        # against 19-20 mm inferior): the PLL attaches on the posterior wall, taken as vertical
        wall = lm["body_posterior_inferior"][0].copy()
        wall[2] = lm["body_posterior_superior"][0][2]
        lm["posterior_wall_superior"] = (wall, "PLL attachment: x, y of body_posterior_inferior at the height of "
                                         "body_posterior_superior (posterior wall taken vertical; the mesh truncates "
                                         "the posterior-superior corner)")
    return lm


LAMINA_FRACTION = 0.2
"""lamina_inferior is taken on the vertical line this fraction of the arch length behind its front."""


def posterior_arch_landmarks(arch: np.ndarray) -> dict:
    """Lamina and spinous-process points from the mid-sagittal section of the posterior arch.

    front = most anterior section x (canal side), tip = most posterior vertex.
    lamina_superior = anterior-superior corner, vertex max(x+z);
    lamina_inferior = lowest intersection of the section with the vertical line
    x = x_front - 0.2 (x_front - x_tip);
    spinous_superior / _inferior = upper / lower intersection of the section with the line
    perpendicular to the process axis (lamina midpoint -> tip) through the axis midpoint.
    """
    lm = {}
    x_front = arch[:, 0].max()
    tip = arch[int(np.argmin(arch[:, 0]))].copy()
    lm["spinous_tip"] = (tip, "most posterior (min x) vertex of the posterior-arch mid-sagittal section")
    lm["lamina_superior"] = (extreme_point(arch, 1, 1),
                             "posterior-arch mid-sagittal section: anterior-superior vertex max(x+z)")
    xl = x_front - LAMINA_FRACTION * (x_front - tip[0])
    hits = line_loop_intersections(arch, np.array([xl, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]))
    lm["lamina_inferior"] = (hits[0][1], "posterior-arch mid-sagittal section: lowest point on x = x_front - "
                             f"{LAMINA_FRACTION:g} x (x_front - x_tip)")
    # the ligamentum flavum of the level below attaches on the anterior surface of this lamina; the
    # mid-sagittal lamina edges of adjacent vertebrae overlap (shingling), so its upper end is
    # taken at mid-height of the lamina rather than at the lower edge
    lm["lamina_middle"] = (0.5 * (lm["lamina_superior"][0] + hits[0][1]),
                           "LF upper attachment: midpoint of lamina_superior and lamina_inferior (anterior "
                           "lamina surface; adjacent lamina edges overlap in the mesh)")
    base = 0.5 * (lm["lamina_superior"][0] + lm["lamina_inferior"][0])
    axis = tip - base
    axis = axis / np.linalg.norm(axis)
    normal = np.array([-axis[2], 0.0, axis[0]])
    if normal[2] < 0:
        normal = -normal
    mid = 0.5 * (base + tip)
    hits = line_loop_intersections(arch, mid, normal)
    lm["spinous_superior"] = (hits[-1][1], "upper border of the posterior-arch section on the perpendicular to "
                              "the lamina-midpoint->tip axis at its midpoint")
    lm["spinous_inferior"] = (hits[0][1], "lower border of the posterior-arch section on the perpendicular to "
                              "the lamina-midpoint->tip axis at its midpoint")
    return lm


def triangle_geometry(points: np.ndarray, tris: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Centroids, unit outward normals and areas of the triangles."""
    P = points[tris]
    n = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
    area = 0.5 * np.linalg.norm(n, axis=1)
    return P.mean(axis=1), n / (2 * area[:, None]), area


FACET_NZ = 0.5
"""|n_z| threshold (facing within 60 deg of up / down) for articular-surface samples."""
SAMPLE_SPACING = 1e-3
"""Surface sampling step (m) for the facet finders."""


def vertical_ray_blocked(p: np.ndarray, own_tri: np.ndarray, direction: int,
                         points: np.ndarray, tris: np.ndarray) -> np.ndarray:
    """For surface samples ``p`` (S, 3) lying on triangles ``own_tri``: does the vertical ray from the
    sample towards +z (direction=+1) or -z (-1) hit another triangle of the same mesh?"""
    P = points[tris]
    lo, hi = P[:, :, :2].min(axis=1), P[:, :, :2].max(axis=1)
    a, v0, v1 = P[:, 0], P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]
    den = v0[:, 0] * v1[:, 1] - v1[:, 0] * v0[:, 1]
    cand = np.where((np.abs(den) > 1e-16)
                    & (hi[:, 0] >= p[:, 0].min()) & (lo[:, 0] <= p[:, 0].max())
                    & (hi[:, 1] >= p[:, 1].min()) & (lo[:, 1] <= p[:, 1].max()))[0]
    blocked = np.zeros(len(p), dtype=bool)
    for start in range(0, len(p), 2000):
        q = p[start: start + 2000]
        wx = q[:, None, 0] - a[None, cand, 0]
        wy = q[:, None, 1] - a[None, cand, 1]
        u = (wx * v1[None, cand, 1] - v1[None, cand, 0] * wy) / den[None, cand]
        v = (v0[None, cand, 0] * wy - wx * v0[None, cand, 1]) / den[None, cand]
        inside = (u >= 0) & (v >= 0) & (u + v <= 1)
        z = a[None, cand, 2] + u * v0[None, cand, 2] + v * v1[None, cand, 2]
        ahead = direction * (z - q[:, None, 2]) > 1e-7
        own = cand[None, :] == own_tri[start: start + 2000, None]
        blocked[start: start + 2000] = np.any(inside & ahead & ~own, axis=1)
    return blocked


def facets_exposed(points, tris, region, facing: int) -> dict:
    """Articular surface as the exposed top (facing=+1) or bottom (facing=-1) of a region.

    Surface samples (1 mm) whose position satisfies ``region(p)``, whose triangle normal faces
    up (n_z >= 0.5) or down (n_z <= -0.5) and whose vertical ray in that direction leaves the mesh
    without hitting it again (i.e. visible from above / below). Returns the area-weighted centroid
    per side {"left": (y > 0), "right": (y < 0)} and the patch areas.
    """
    _, n, _ = triangle_geometry(points, tris)
    p, w, ti = sample_surface(points, tris, SAMPLE_SPACING)
    sel = region(p) & (facing * n[ti, 2] >= FACET_NZ)
    p, w, ti = p[sel], w[sel], ti[sel]
    keep = ~vertical_ray_blocked(p, ti, facing, points, tris)
    out, area, normal = {}, {}, {}
    for side, sign in (("left", 1), ("right", -1)):
        m = keep & (np.sign(p[:, 1]) == sign)
        if not m.any():
            raise ValueError("no exposed facet surface found")
        out[side] = (w[m, None] * p[m]).sum(axis=0) / w[m].sum()
        area[side] = float(w[m].sum())
        mean = (w[m, None] * n[ti[m]]).sum(axis=0)
        normal[side] = mean / np.linalg.norm(mean)
    return {"points": out, "area": area, "normals": normal}


CONDYLE_RADIUS = 8e-3
"""Horizontal search radius (m) around the C1 superior facet centre for the occipital condyle."""
CONTACT_BAND = 1.5e-3
CONTACT_MIN_ABS_Y = 7e-3


def facets_by_contact(points_a, tris_a, points_b, tris_b) -> dict:
    """Contact patch of mesh a with mesh b, per side: area-weighted centroid of the surface samples
    of a (1 mm) with |y| >= 7 mm whose distance to b's samples is within 1.5 mm of the minimum
    on that side. Used where the HYOID meshes touch (lateral atlanto-axial joints)."""
    from scipy.spatial import cKDTree

    pa, wa, _ = sample_surface(points_a, tris_a, SAMPLE_SPACING)
    pb, _, _ = sample_surface(points_b, tris_b, SAMPLE_SPACING)
    ma, mb = np.abs(pa[:, 1]) >= CONTACT_MIN_ABS_Y, np.abs(pb[:, 1]) >= CONTACT_MIN_ABS_Y
    pa, wa, pb = pa[ma], wa[ma], pb[mb]
    # only samples of a near b matter: prefilter on b's bounding box grown by 10 mm
    near = np.all((pa >= pb.min(axis=0) - 0.01) & (pa <= pb.max(axis=0) + 0.01), axis=1)
    pa, wa = pa[near], wa[near]
    dist, _ = cKDTree(pb).query(pa, distance_upper_bound=0.02)
    out, gaps, area = {}, {}, {}
    for side, sign in (("left", 1), ("right", -1)):
        m = sign * pa[:, 1] > 0
        dmin = dist[m].min()
        m &= dist <= dmin + CONTACT_BAND
        out[side] = (wa[m, None] * pa[m]).sum(axis=0) / wa[m].sum()
        gaps[side] = float(dmin)
        area[side] = float(wa[m].sum())
    return {"points": out, "min_gap": gaps, "area": area}


# ----------------------------------------------------------------------------------------------
# Model assembly: meshes in the global frame, T1 isolation, per-body landmarks
# ----------------------------------------------------------------------------------------------
BODY_MAP = [  # our label, HYOID body, expected mesh file
    ("C0", "skull", "skull.vtp"),
    ("C1", "cerv1", "cerv1.vtp"),
    ("C2", "cerv2", "cerv2.vtp"),
    ("C3", "cerv3", "cerv3.vtp"),
    ("C4", "cerv4", "cerv4.vtp"),
    ("C5", "cerv5", "cerv5.vtp"),
    ("C6", "cerv6", "cerv6.vtp"),
    ("C7", "cerv7", "rotatedcerv7.vtp"),
    ("T1", "spine", "tlspine.vtp"),
]
JOINT_MAP = [  # level, upper, lower, HYOID CustomJoint (its child offset frame origin = joint centre)
    ("C0-C1", "C0", "C1", "aux1jnt"),
    ("C1-C2", "C1", "C2", "aux2jnt"),
    ("C2-C3", "C2", "C3", "aux3jnt"),
    ("C3-C4", "C3", "C4", "aux4jnt"),
    ("C4-C5", "C4", "C5", "aux5jnt"),
    ("C5-C6", "C5", "C6", "aux6jnt"),
    ("C6-C7", "C6", "C7", "aux7jnt"),
    ("C7-T1", "C7", "T1", "auxt1jnt"),
]
DENSITY_LEVELS = ["C3", "C4", "C5", "C6", "C7"]


def global_rotation_translation(X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(R, t) mapping body-frame OpenSim coordinates to our (unshifted) global axes."""
    return OS_TO_OURS @ X[:3, :3], OS_TO_OURS @ X[:3, 3]


def isolate_top_component(points: np.ndarray, tris: np.ndarray) -> tuple[np.ndarray, np.ndarray, dict]:
    """T1 from tlspine.vtp: the vertex-connected component with the highest centroid.

    tlspine.vtp is a set of separate closed shells (vertebrae T1-L5, sacrum and some disc
    plates); the highest one is T1 (the T1-T2 disc shell lies below its centroid). Returns the
    component's points, re-indexed triangles and a summary.
    """
    labels = connected_components(len(points), tris)
    ncomp = int(labels.max()) + 1
    zc = np.array([points[labels == k, 2].mean() for k in range(ncomp)])
    top = int(np.argmax(zc))
    idx = np.where(labels == top)[0]
    remap = -np.ones(len(points), dtype=int)
    remap[idx] = np.arange(len(idx))
    keep = np.all(labels[tris] == top, axis=1)
    sizes = np.bincount(labels)
    info = {"n_components": ncomp, "component_vertices": int(len(idx)),
            "component_sizes": sorted(set(int(s) for s in sizes)),
            "second_highest_centroid_gap_m": float(np.sort(zc)[-1] - np.sort(zc)[-2])}
    return points[idx], remap[tris[keep]], info


def load_bodies(shared: Path) -> dict:
    """Parse HYOID, pose it at the default coordinates and load every body mesh in our
    (unshifted) global axes. Returns a dict with the model, transforms and per-label mesh data."""
    hdir = shared / HYOID_REL
    model = parse_osim(hdir / OSIM_NAME)
    body_X, joint_X = body_global_transforms(model)
    zero_q = {k: 0.0 for k in model["coord_defaults"]}
    body_X0, _ = body_global_transforms(model, zero_q)
    meshes = {}
    for label, body, mesh_file in BODY_MAP:
        if mesh_file not in model["bodies"][body]["meshes"]:
            raise ValueError(f"{body}: mesh {mesh_file} not attached in the .osim")
        R, t = global_rotation_translation(body_X[body])
        mesh = read_vtp(hdir / "Geometry" / mesh_file)
        tris = triangulate(mesh)
        pts = mesh["points"] @ R.T + t
        entry = {"body": body, "file": mesh_file, "R": R, "t": t}
        if label == "T1":
            pts, tris, info = isolate_top_component(pts, tris)
            entry["isolation"] = info
        entry["points"], entry["tris"] = pts, tris
        entry["topology"] = check_closed(tris)
        meshes[label] = entry
    # effect of the (tiny) default coordinate values versus an exactly zero pose
    shift = max(float(np.linalg.norm(body_X[b][:3, 3] - body_X0[b][:3, 3])) for _, b, _ in BODY_MAP)
    angle = max(float(np.arccos(np.clip((np.trace(body_X[b][:3, :3]) - 1) / 2, -1, 1))) for _, b, _ in BODY_MAP)
    return {"model": model, "body_X": body_X, "joint_X": joint_X, "meshes": meshes,
            "default_pose": {"max_body_rotation_rad": angle, "max_origin_shift_vs_zero_pose_m": shift}}


def compute_landmarks(meshes: dict) -> tuple[list, dict]:
    """All landmarks (unshifted global frame) as a list of (body, name, point, method), plus
    diagnostics (facet-pair gaps, C1-C2 contact gaps)."""
    rows, diag = [], {}

    def add(body, name, p, method):
        rows.append((body, name, np.asarray(p, dtype=float), method))

    # --- subaxial vertebrae and T1 -------------------------------------------------------------
    arch_front = {}
    for label in ["C2", "C3", "C4", "C5", "C6", "C7", "T1"]:
        m = meshes[label]
        body, arch = split_anterior_posterior(midsagittal_loops(m["points"], m["tris"]), label)
        lm = vertebral_body_landmarks(body, is_c2=(label == "C2"))
        lm.update(posterior_arch_landmarks(arch))
        x_lo = arch[:, 0].max() - 4e-3
        x_hi = lm["body_posterior_inferior"][0][0] + 3e-3
        arch_front[label] = arch[:, 0].max()

        def pillar(p, x_lo=x_lo, x_hi=x_hi):
            return (p[:, 0] >= x_lo) & (p[:, 0] <= x_hi) & (np.abs(p[:, 1]) >= 10e-3)

        pillar_txt = ("area-weighted centroid of the surface facing {} (|n_z|>=0.5) and exposed (vertical ray "
                      "leaves the mesh) in the articular-pillar box x in [arch front - 4 mm; posterior-inferior "
                      "rim + 3 mm] and |y|>=10 mm")
        if label != "C2":
            f = facets_exposed(m["points"], m["tris"], pillar, +1)
            lm["facet_superior_left"] = (f["points"]["left"], pillar_txt.format("up"))
            lm["facet_superior_right"] = (f["points"]["right"], pillar_txt.format("up"))
            # a direction (unit vector), not a point: orientation of the facet contact plane
            for side in ("left", "right"):
                lm[f"facet_superior_normal_{side}"] = (
                    f["normals"][side], "DIRECTION (unit vector, not a point): area-weighted mean outward normal "
                    "of the facet_superior surface samples")
        f = facets_exposed(m["points"], m["tris"], pillar, -1)
        lm["facet_inferior_left"] = (f["points"]["left"], pillar_txt.format("down"))
        lm["facet_inferior_right"] = (f["points"]["right"], pillar_txt.format("down"))
        for name, (p, method) in lm.items():
            add(label, name, p, method)

    # --- C1 ------------------------------------------------------------------------------------
    m1 = meshes["C1"]
    ant, post = split_anterior_posterior(midsagittal_loops(m1["points"], m1["tris"]), "C1")
    add("C1", "anterior_arch", polygon_centroid_xz(ant), "area centroid of the anterior-arch mid-sagittal section")
    add("C1", "posterior_arch", polygon_centroid_xz(post), "area centroid of the posterior-arch mid-sagittal section")
    add("C1", "posterior_tubercle", post[int(np.argmin(post[:, 0]))],
        "most posterior (min x) vertex of the posterior-arch mid-sagittal section")
    x_in_lo, x_in_hi = post[:, 0].max(), ant[:, 0].min()

    def c1_mass(p):
        ay = np.abs(p[:, 1])
        return (p[:, 0] >= x_in_lo) & (p[:, 0] <= x_in_hi) & (ay >= 8e-3) & (ay <= 25e-3)

    c1_sup = facets_exposed(m1["points"], m1["tris"], c1_mass, +1)["points"]
    txt = ("area-weighted centroid of the up-facing (n_z>=0.5) exposed surface of the lateral mass: x between "
           "the inner faces of the arches; 8 mm<=|y|<=25 mm (medial to the foramina transversaria)")
    add("C1", "facet_superior_left", c1_sup["left"], txt)
    add("C1", "facet_superior_right", c1_sup["right"], txt)
    m2 = meshes["C2"]
    c12 = facets_by_contact(m1["points"], m1["tris"], m2["points"], m2["tris"])
    c21 = facets_by_contact(m2["points"], m2["tris"], m1["points"], m1["tris"])
    diag["C1_C2_min_gap_m"] = {"C1_to_C2": c12["min_gap"], "C2_to_C1": c21["min_gap"]}
    txt = ("contact patch with {}: area-weighted centroid of surface samples (1 mm) with |y|>=7 mm within "
           "1.5 mm of the minimum distance to the {} mesh")
    add("C1", "facet_inferior_left", c12["points"]["left"], txt.format("C2", "C2"))
    add("C1", "facet_inferior_right", c12["points"]["right"], txt.format("C2", "C2"))
    add("C2", "facet_superior_left", c21["points"]["left"], txt.format("C1", "C1"))
    add("C2", "facet_superior_right", c21["points"]["right"], txt.format("C1", "C1"))

    # --- C0 (skull) ----------------------------------------------------------------------------
    m0 = meshes["C0"]
    z_c1_top = m1["points"][:, 2].max()
    g = m0["points"]
    cond = {}
    for side in ("left", "right"):
        c = c1_sup[side]
        sel = (np.hypot(g[:, 0] - c[0], g[:, 1] - c[1]) <= CONDYLE_RADIUS) & (g[:, 2] > c[2])
        zmin = g[sel, 2].min()
        cond[side] = g[sel & (g[:, 2] <= zmin + 1.5e-3)].mean(axis=0)
    txt = ("mean of the skull vertices within 1.5 mm of the lowest skull vertex within 8 mm (horizontal) of the "
           "C1 superior facet centre")
    add("C0", "occipital_condyle_left", cond["left"], txt)
    add("C0", "occipital_condyle_right", cond["right"], txt)
    add("C0", "occipital_condyle_centre", 0.5 * (cond["left"] + cond["right"]),
        "midpoint of the occipital condyles")
    # foramen magnum: the mesh closes it with a lid of long triangles; its mid-sagittal chord
    best = None
    for chain, closed in plane_section(g, m0["tris"], 1, 0.0):
        nseg = len(chain) if closed else len(chain) - 1
        for i in range(nseg):
            a, b = chain[i], chain[(i + 1) % len(chain)]
            inside = all(x_in_lo - 10e-3 <= p[0] <= x_in_hi + 10e-3 and p[2] < z_c1_top + 30e-3 for p in (a, b))
            L = float(np.linalg.norm(b - a))
            if inside and (best is None or L > best[0]):
                best = (L, a, b)
    if best is None or best[0] < 15e-3:
        raise ValueError("foramen magnum chord not found in the skull mid-sagittal section")
    a, b = sorted([best[1], best[2]], key=lambda p: -p[0])
    diag["foramen_magnum_length_m"] = best[0]
    txt = ("{} end of the foramen-magnum chord: longest segment of the skull mid-sagittal section above the "
           "C1 ring (the mesh spans the foramen with a lid)")
    add("C0", "basion", a, txt.format("anterior"))
    add("C0", "opisthion", b, txt.format("posterior"))

    # --- diagnostics: distance between paired facet centres ------------------------------------
    pos = {(r[0], r[1]): r[2] for r in rows}
    pairs = {}
    order = ["C1", "C2", "C3", "C4", "C5", "C6", "C7", "T1"]
    for up, lo in zip(order[:-1], order[1:]):
        pairs[f"{up}-{lo}"] = {s: float(np.linalg.norm(pos[(up, f"facet_inferior_{s}")] - pos[(lo, f"facet_superior_{s}")]))
                               for s in ("left", "right")}
    pairs["C0-C1"] = {s: float(np.linalg.norm(pos[("C0", f"occipital_condyle_{s}")] - pos[("C1", f"facet_superior_{s}")]))
                      for s in ("left", "right")}
    diag["facet_pair_distance_m"] = pairs
    return rows, diag


def compute_bodies(data: dict) -> tuple[list, dict]:
    """Inertial rows per body (unshifted global frame) and diagnostics."""
    model, meshes = data["model"], data["meshes"]
    hb = model["bodies"]
    vol, cen, Iunit = {}, {}, {}
    for label in [lab for lab, _, _ in BODY_MAP]:
        m = meshes[label]
        if label == "C0":
            continue
        if m["topology"]["open_or_nonmanifold_edges"] or m["topology"]["orientation_defects"]:
            raise ValueError(f"{label}: mesh not closed / not consistently oriented: {m['topology']}")
        vol[label], cen[label], Iunit[label] = mesh_inertia(m["points"], m["tris"])
    dens = {lab: hb[meshes[lab]["body"]]["mass"] / vol[lab] for lab in DENSITY_LEVELS}
    rho = float(np.mean(list(dens.values())))
    rows, diag = [], {"mesh_volume_m3": vol, "density_kg_m3": dens, "mean_density_C3_C7_kg_m3": rho,
                      "centroid_minus_hyoid_cg_m": {}, "parallel_axis_fraction": {}}
    for label, body, mesh_file in BODY_MAP:
        m = meshes[label]
        R, t = m["R"], m["t"]
        if label == "C0":
            mass = hb[body]["mass"]
            cg = R @ hb[body]["mass_center"] + t
            I = R @ hb[body]["inertia"] @ R.T
            src = ("HYOID 1.2 skull mass 4.3 kg (Mortensen 2018); the HYOID jaw body has 0 kg so the head is the "
                   "skull alone", "HYOID 1.2 skull mass_center", "HYOID 1.2 skull inertia (diagonal) rotated into our axes")
            # informative only: the skull mesh is not closed (open edges), its centroid is approximate
            _, c_sk, _ = mesh_inertia(m["points"], m["tris"])
            diag["centroid_minus_hyoid_cg_m"][label] = (c_sk - cg).tolist()
        elif label == "T1":
            mass = rho * vol[label]
            cg = cen[label]
            I = rho * Iunit[label]
            src = (f"T1 mesh volume x mean density of C3-C7 (HYOID mass / mesh volume = {rho:.0f} kg/m3)",
                   "centroid of the T1 shell of tlspine.vtp (top connected component)",
                   "uniform-density solid of the T1 shell of tlspine.vtp")
        else:
            mass = hb[body]["mass"]
            cg = R @ hb[body]["mass_center"] + t
            I = mass / vol[label] * Iunit[label]
            d = cen[label] - cg
            diag["centroid_minus_hyoid_cg_m"][label] = d.tolist()
            diag["parallel_axis_fraction"][label] = float(mass * d @ d / (np.trace(I) / 3))
            src = (f"HYOID 1.2 {body} mass (Mortensen 2018)", f"HYOID 1.2 {body} mass_center",
                   f"uniform-density solid of HYOID mesh {mesh_file} scaled to HYOID mass, about its centroid "
                   "(HYOID inertia 0.02/0.08/0.02 is a placeholder)")
        rows.append({"body": label, "mass": float(mass), "cg": cg, "I": 0.5 * (I + I.T), "src": src})
    return rows, diag


# ----------------------------------------------------------------------------------------------
# Output
# ----------------------------------------------------------------------------------------------
BODIES_COLUMNS = ["body", "mass_kg", "cg_x_m", "cg_y_m", "cg_z_m", "Ixx_kgm2", "Iyy_kgm2", "Izz_kgm2",
                  "Ixy_kgm2", "Ixz_kgm2", "Iyz_kgm2", "mass_source", "cg_source", "inertia_source"]
LANDMARK_COLUMNS = ["body", "landmark", "x_m", "y_m", "z_m", "method"]
JOINT_COLUMNS = ["level", "upper", "lower", "x_m", "y_m", "z_m", "source"]


def fmt_length(v: float) -> str:
    """Metres rounded to 1e-7 m (fixed notation, no negative zero)."""
    return f"{round(float(v), 7) + 0.0:.7f}"


def fmt_mass(v: float) -> str:
    """Kilograms rounded to 1e-9 kg."""
    return f"{round(float(v), 9) + 0.0:.9f}"


def fmt_inertia(v: float) -> str:
    """kg m^2 rounded to 1e-12 kg m^2 (about 7 significant digits for cervical vertebrae)."""
    return f"{round(float(v), 12) + 0.0:.12f}"


def _write_csv(path: Path, columns: list, rows: list) -> None:
    """Write a CSV with ``\n`` line endings (csv-module quoting of texts containing commas)."""
    import csv

    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(columns)
        w.writerows(rows)


def sha1_file(path: Path) -> str:
    """Hex SHA-1 of a file."""
    h = hashlib.sha1()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 16), b""):
            h.update(chunk)
    return h.hexdigest()


def source_commit(readme: Path) -> str:
    """Commit of the upstream repository as recorded in the reference folder's README ("commit
    `<sha>`", a line break allowed after "commit")."""
    import re

    m = re.search(r"commit\s+`([0-9a-f]{40})`", readme.read_text(encoding="utf-8"))
    if not m:
        raise ValueError(f"no commit hash in {readme}")
    return m.group(1)


def derive(shared: Path) -> dict:
    """Run the whole derivation; returns rows for the three tables plus diagnostics (global frame,
    origin at the T1 superior end-plate centre)."""
    data = load_bodies(shared)
    lm_rows, lm_diag = compute_landmarks(data["meshes"])
    body_rows, body_diag = compute_bodies(data)
    origin = next(p for b, n, p, _ in lm_rows if b == "T1" and n == "endplate_superior_centre").copy()
    landmarks = [(b, n, p if "_normal_" in n else p - origin, meth) for b, n, p, meth in lm_rows]
    for r in body_rows:
        r["cg"] = r["cg"] - origin
    joints = []
    for level, up, lo, jname in JOINT_MAP:
        p = OS_TO_OURS @ data["joint_X"][jname][:3, 3] - origin
        joints.append((level, up, lo, p, f"HYOID 1.2 CustomJoint {jname}: child-frame origin at default pose"))
    landmarks, body_rows, joints, asymmetry = symmetrise(landmarks, body_rows, joints)
    return {"data": data, "origin_unshifted": origin, "landmarks": landmarks, "bodies": body_rows,
            "joints": joints, "diag": {**lm_diag, **body_diag, "max_left_right_asymmetry_m": asymmetry}}


def symmetrise(landmarks, body_rows, joints):
    """Make the model exactly symmetric about y = 0 (the meshes mirror within 0.5 mm).

    Left/right landmark pairs get the mean x, z and +/- the mean |y| (directions, ``*_normal_*``:
    the normalised mean of one and the mirror image of the other); mid-sagittal landmarks, CGs
    and joint centres get y = 0; the inertia products Ixy, Iyz are set to 0. Without this a purely
    sagittal load would excite sub-millimetre lateral motion from mesh noise alone. Returns the
    largest change made [m] so it is reported in the provenance.
    """
    by_key = {(b, n): p for b, n, p, _ in landmarks}
    largest = 0.0
    out = []
    for body, name, point, method in landmarks:
        new = point.copy()
        for side, other in (("_left", "_right"), ("_right", "_left")):
            if name.endswith(side):
                mirror = by_key[(body, name[: -len(side)] + other)]
                if "_normal_" in name:
                    # a direction: average with the mirror image of its partner (y reflected), so
                    # a medially pointing normal stays medial (the point rule below would force
                    # the left y positive)
                    new = 0.5 * (point + mirror * np.array([1.0, -1.0, 1.0]))
                    new /= np.linalg.norm(new)
                else:
                    sign = 1.0 if side == "_left" else -1.0
                    new = np.array([0.5 * (point[0] + mirror[0]), sign * 0.5 * (abs(point[1]) + abs(mirror[1])),
                                    0.5 * (point[2] + mirror[2])])
                break
        else:
            new[1] = 0.0
        largest = max(largest, float(np.max(np.abs(new - point))))
        out.append((body, name, new, method))
    for r in body_rows:
        largest = max(largest, abs(float(r["cg"][1])))
        r["cg"] = np.array([r["cg"][0], 0.0, r["cg"][2]])
        inertia = r["I"].copy()
        inertia[0, 1] = inertia[1, 0] = inertia[1, 2] = inertia[2, 1] = 0.0
        r["I"] = inertia
    joints = [(level, up, lo, np.array([p[0], 0.0, p[2]]), source) for level, up, lo, p, source in joints]
    return out, body_rows, joints, largest


def lordosis_deg(landmarks: list) -> float:
    """C2-C7 lordosis: angle between the C2 and C7 inferior end-plate lines (anterior-inferior minus
    posterior-inferior rim, mid-sagittal plane), positive when C2 is extended relative to C7."""
    pos = {(b, n): p for b, n, p, _ in landmarks}

    def incl(level):
        v = pos[(level, "body_anterior_inferior")] - pos[(level, "body_posterior_inferior")]
        return np.degrees(np.arctan2(v[2], v[0]))

    return float(incl("C2") - incl("C7"))


def write_outputs(res: dict, shared: Path, out: Path) -> None:
    """Write bodies.csv, landmarks.csv, joints.csv and geometry_provenance.yaml into ``out``."""
    import yaml

    out.mkdir(parents=True, exist_ok=True)
    brows = []
    for r in res["bodies"]:
        I = r["I"]
        brows.append([r["body"], fmt_mass(r["mass"]), *map(fmt_length, r["cg"]),
                      *map(fmt_inertia, (I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2])), *r["src"]])
    _write_csv(out / "bodies.csv", BODIES_COLUMNS, brows)
    _write_csv(out / "landmarks.csv", LANDMARK_COLUMNS,
               [[b, n, *map(fmt_length, p), meth] for b, n, p, meth in res["landmarks"]])
    _write_csv(out / "joints.csv", JOINT_COLUMNS,
               [[lev, up, lo, *map(fmt_length, p), src] for lev, up, lo, p, src in res["joints"]])
    yaml_text = yaml.safe_dump(provenance(res, shared), sort_keys=False, allow_unicode=True, width=100)
    (out / "geometry_provenance.yaml").write_text(yaml_text, encoding="utf-8")


def _r(v, nd=7):
    """Round floats (nested) for the provenance file."""
    if isinstance(v, dict):
        return {k: _r(x, nd) for k, x in v.items()}
    if isinstance(v, (list, tuple, np.ndarray)):
        return [_r(x, nd) for x in v]
    if isinstance(v, (float, np.floating)):
        return float(f"{float(v):.{nd}g}")
    return v


def provenance(res: dict, shared: Path) -> dict:
    """Provenance record (sources with SHA-1, frames, origin, methods, diagnostics, caveats)."""
    hdir = shared / HYOID_REL
    files = [hdir / "README.md", hdir / OSIM_NAME] + [hdir / "Geometry" / f for _, _, f in BODY_MAP]
    data, diag = res["data"], res["diag"]
    pos = {(b, n): p for b, n, p, _ in res["landmarks"]}
    levels = ["C2", "C3", "C4", "C5", "C6", "C7", "T1"]
    discs = {f"{u}-{l}": float(pos[(u, "endplate_inferior_centre")][2] - pos[(l, "endplate_superior_centre")][2])
             for u, l in zip(levels[:-1], levels[1:])}
    rg = {r["body"]: np.sqrt(np.linalg.eigvalsh(r["I"]) / r["mass"]).tolist() for r in res["bodies"]}
    t1 = data["meshes"]["T1"]["isolation"]
    return {
        "description": "Body inertial data, vertebral landmarks and joint centres of spine_model derived from the "
                       "OpenSim HYOID 1.2 head-neck model (default upright pose).",
        "generated_by": "derivation/geometry.py (deterministic; rerun reproduces the files byte for byte)",
        "outputs": ["spine_model/model/data/bodies.csv", "spine_model/model/data/landmarks.csv", "spine_model/model/data/joints.csv",
                    "spine_model/model/data/geometry_provenance.yaml"],
        "source": {
            "model": "HYOID 1.2 (HYOID_1.2_ScaledStrenght_UpdatedInertia.osim, OpenSim 4.0 format)",
            "citation": "Mortensen JD, Vasavada AN, Merryweather AS (2018) PLoS ONE 13(6):e0199912; base model "
                        "Vasavada AN, Li S, Delp SL (1998) Spine 23(4):412-422",
            "repository": "MyoHub/myoconverter, folder models/osim/Neck6D/",
            "commit": source_commit(hdir / "README.md"),
            "licence": "MIT (model, LICENSE_model_MIT.txt, copyright 2018); myoconverter repository Apache-2.0",
            "files": [{"path": str(f.relative_to(shared)), "sha1": sha1_file(f)} for f in files],
        },
        "frames": {
            "opensim": "x anterior, y superior, z right (ground; gravity 0 -9.80665 0)",
            "ours": "x anterior, y left, z superior",
            "mapping": "ours = (x_os, -z_os, y_os) (proper rotation); inertia I_ours = M I_os M^T",
            "origin": "centre of the T1 superior end plate (midpoint of its mid-sagittal anterior and posterior rim "
                      "points), i.e. T1 endplate_superior_centre = (0, 0, 0); axes parallel to OpenSim ground",
            "origin_in_opensim_ground_m": _r((OS_TO_OURS.T @ res["origin_unshifted"]).tolist()),
            "pose": "HYOID default pose: CustomJoint offsets composed ground -> spine -> cerv7 ... cerv1 -> skull "
                    "(all offset orientations are zero) with every coordinate at its default value, including "
                    "the SpatialTransform (SimmSpline/Linear) rotations at those values",
            "default_pose_effect": _r(data["default_pose"], 3),
            "midsagittal_plane": "y = 0 (OpenSim z = 0, contains all HYOID joint centres and mass centres); the "
                                 "cervical meshes are mirror-symmetric about planes within 0.2 mm of it",
        },
        "units_and_rounding": "SI; lengths rounded to 1e-7 m, masses to 1e-9 kg, inertias to 1e-12 kg m^2",
        "bodies": {
            "C0": "HYOID skull: mass, mass_center and inertia from the .osim (jaw body: 0 kg)",
            "C1-C7": "HYOID cerv1..cerv7 mass and mass_center; inertia of the mesh (cerv1..cerv6.vtp, "
                     "rotatedcerv7.vtp) as a uniform-density closed solid scaled to the HYOID mass, taken about "
                     "the mesh centroid (not shifted to the HYOID CG; the parallel-axis term is listed below)",
            "T1": "top connected component of tlspine.vtp (see t1_isolation); mass = volume x mean density of "
                  "C3-C7 (HYOID mass / mesh volume); CG = centroid; inertia from the mesh",
            "inertia_method": "divergence theorem: signed tetrahedra (centroid ref, triangle); covariance "
                              "det(A) A C0 A^T with C0 = [[2,1,1],[1,2,1],[1,1,2]]/120; I = tr(C) 1 - C about the "
                              "centroid; polygons fan-triangulated; meshes checked closed and consistently "
                              "oriented (every edge used once in each direction)",
        },
        "t1_isolation": {"method": "vertex-connected components of tlspine.vtp; T1 = component with the highest "
                                   "centroid (a closed 212-vertex vertebra shell)", **t1},
        "landmark_methods": {
            "midsagittal_section": "mesh section with y = 0 chained into closed loops; for C2-T1 the anterior "
                                   "loop is the vertebral body, the posterior one the lamina + spinous process; for "
                                   "C1 the anterior and posterior arches",
            "body_rims": "vertices of the body section extreme in the diagonal directions: anterior-superior "
                         "max(x+z), anterior-inferior max(x-z), posterior-superior max(z-x), posterior-inferior "
                         "max(-x-z)",
            "endplate_centres": "midpoint of the anterior and posterior rim points of the end plate",
            "C2_superior": "no superior end plate: the C2 section runs from the anterior-inferior rim straight to "
                           "the dens; endplate_superior_centre, body_anterior_superior and "
                           "body_posterior_superior are omitted and dens_tip (highest section vertex) given",
            "lamina": "lamina_superior = anterior-superior vertex max(x+z) of the arch section; lamina_inferior = "
                      "lowest point of the arch section on the vertical line 20 % of the arch length behind "
                      "its front",
            "spinous": "spinous_tip = most posterior vertex of the arch section; spinous_superior / _inferior = "
                       "upper / lower border of the arch section on the perpendicular to the axis "
                       "lamina midpoint -> tip at the axis midpoint",
            "facets_C2inf_C3_T1": "area-weighted centroid of the surface (1 mm samples) facing up (superior facet, "
                                  "n_z >= 0.5) or down (inferior, n_z <= -0.5) and exposed (a vertical ray in that "
                                  "direction leaves the mesh) inside the articular-pillar box x in [arch front - "
                                  "4 mm, posterior-inferior rim + 3 mm], |y| >= 10 mm",
            "facets_C1_C2": "C1 inferior and C2 superior (lateral atlanto-axial joint; the meshes touch): contact "
                            "patch = surface samples (1 mm) with |y| >= 7 mm within 1.5 mm of the minimum "
                            "distance to the other mesh, area-weighted centroid; C1 superior: exposed up-facing "
                            "surface of the lateral mass (x between the arches' inner faces, 8 mm <= |y| <= 25 mm)",
            "C0": "occipital condyle = mean of the skull vertices within 1.5 mm of the lowest skull vertex within "
                  "8 mm (horizontal) of the C1 superior facet centre, per side; centre = midpoint; basion / "
                  "opisthion = anterior / posterior end of the foramen-magnum chord (the mesh closes the foramen "
                  "with a lid of long triangles; its mid-sagittal chord is the longest segment of the skull "
                  "section above the C1 ring)",
            "C1": "anterior_arch / posterior_arch = area centroids of the arch mid-sagittal sections; "
                  "posterior_tubercle = most posterior vertex of the posterior-arch section",
            "disc_height": "z of the upper vertebra's endplate_inferior_centre minus z of the lower one's "
                           "endplate_superior_centre",
            "lordosis": "C2-C7 angle between the C2 and C7 inferior end-plate lines (anterior-inferior minus "
                        "posterior-inferior rim, sagittal plane), positive when C2 is extended relative to C7",
            "symmetry": ("symmetrised (symmetrise): left/right pairs averaged to exact mirror images, mid-sagittal points, "
                         "CGs and joint centres at y = 0, Ixy = Iyz = 0; largest change "
                         f"{res['diag']['max_left_right_asymmetry_m'] * 1e3:.2f} mm"),
        },
        "joints": "HYOID CustomJoint child-frame origins (aux1jnt = C0-C1 ... aux7jnt = C6-C7, auxt1jnt = C7-T1) "
                  "in the default pose",
        "results": _r({
            "mesh_centroid_minus_hyoid_cg_m": diag["centroid_minus_hyoid_cg_m"],
            "parallel_axis_term_over_mean_moment": diag["parallel_axis_fraction"],
            "mesh_volume_m3": diag["mesh_volume_m3"],
            "density_kg_m3": diag["density_kg_m3"],
            "mean_density_C3_C7_kg_m3": diag["mean_density_C3_C7_kg_m3"],
            "principal_radii_of_gyration_m": rg,
            "disc_height_m": discs,
            "lordosis_C2_C7_deg": lordosis_deg(res["landmarks"]),
            "facet_pair_distance_m": diag["facet_pair_distance_m"],
            "C1_C2_min_gap_m": diag["C1_C2_min_gap_m"],
            "foramen_magnum_length_m": diag["foramen_magnum_length_m"],
        }, 4),
        "caveats": [
            "HYOID cervical inertias (0.02/0.08/0.02 kg m^2) are placeholders and were replaced by mesh inertias.",
            "HYOID vertebral masses (0.42-0.59 kg) are neck-segment masses (about 30x bone density on the bone "
            "meshes); the bone-shaped inertia scaled to them likely underestimates a segment's inertia.",
            "The jaw is 0 kg in HYOID; the head (C0) is the skull body only.",
            "Meshes are coarse (142 vertices per C2-C7 vertebra): landmarks are uncertain by about 1-3 mm. The "
            "posterior wall of the C3-C7 bodies runs obliquely in the mid-sagittal section, so the "
            "posterior-superior rim lies 7-11 mm anterior of the posterior-inferior rim (superior end plates "
            "12-13 mm deep, inferior ones 19-20 mm; PLL segments built from these rims are inclined).",
            "In the mid-sagittal plane the posterior arches of adjacent vertebrae overlap in height (C2-C3, "
            "C3-C4: the upper lamina_inferior lies about 2 mm below the lower lamina_superior), so ligamentum "
            "flavum segments between these points are short (4-7 mm) and far from vertical.",
            "rotatedcerv7.vtp is cerv6.vtp rotated by about 3 deg in the sagittal plane (same volume and "
            "principal moments): HYOID's C7 has C6's shape (no long C7 spinous process).",
            "Facet centres of adjacent vertebrae do not coincide: the meshes leave gaps at the facet joints, "
            "paired centres are 8-13 mm apart for C2-C3 ... C7-T1 (0.2-0.4 mm at C1-C2, where the meshes "
            "touch); the skull mesh is 8 mm above C1 at its closest (condyle to C1 facet 13 mm).",
            "The skull mesh is not closed (6 open edges); its centroid in results is indicative only.",
            "T1 is not a separate HYOID body (it is part of the 70 kg spine body with placeholder inertia); its "
            "mass is a density-based estimate.",
        ],
    }


def print_summary(res: dict) -> None:
    """Human-readable summary of masses, CG offsets, radii of gyration, discs and lordosis."""
    diag = res["diag"]
    print("body   mass[kg]   CG [mm] (x y z)              principal r_g [cm]   mesh centroid - HYOID CG [mm]")
    for r in res["bodies"]:
        rg = np.sqrt(np.linalg.eigvalsh(r["I"]) / r["mass"]) * 100
        d = diag["centroid_minus_hyoid_cg_m"].get(r["body"])
        ds = "" if d is None or r["body"] == "T1" else " ".join(f"{v * 1e3:6.2f}" for v in d) + \
            f"  |d|={np.linalg.norm(d) * 1e3:.2f}"
        print(f"{r['body']:4s} {r['mass']:9.4f}  " + " ".join(f"{v * 1e3:8.2f}" for v in r["cg"]) +
              "     " + " ".join(f"{v:5.2f}" for v in rg) + "    " + ds)
    pos = {(b, n): p for b, n, p, _ in res["landmarks"]}
    levels = ["C2", "C3", "C4", "C5", "C6", "C7", "T1"]
    for u, l in zip(levels[:-1], levels[1:]):
        h = pos[(u, "endplate_inferior_centre")][2] - pos[(l, "endplate_superior_centre")][2]
        print(f"disc {u}-{l}: {h * 1e3:.2f} mm")
    print(f"lordosis C2-C7 (inferior end plates): {lordosis_deg(res['landmarks']):.1f} deg")
    for lev, d in diag["facet_pair_distance_m"].items():
        print(f"facet pair {lev}: left {d['left'] * 1e3:.1f} mm, right {d['right'] * 1e3:.1f} mm")


def main(argv=None) -> int:
    """Command-line entry point."""
    return run(__doc__, derive, write_outputs, print_summary, argv)


if __name__ == "__main__":
    sys.exit(main())
