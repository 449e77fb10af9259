#!/usr/bin/env python
"""CORE (temporary, will be replaced)."""
from __future__ import annotations

import argparse
import base64
import hashlib
import struct
import sys
import xml.etree.ElementTree as ET
import zlib
from pathlib import Path

import numpy as np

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


def to_ours(X_or_p: np.ndarray) -> np.ndarray:
    """Map an OpenSim-ground point array (..., 3) to our axes."""
    return np.asarray(X_or_p) @ OS_TO_OURS.T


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
            out.append((np.array([point(e) for e in chain]), closed))
    return out


def sample_surface(points: np.ndarray, tris: np.ndarray, spacing: float) -> tuple[np.ndarray, np.ndarray]:
    """Deterministic, roughly uniform surface samples of a triangle mesh.

    Each triangle is split into n^2 congruent sub-triangles, n = ceil(longest edge / spacing);
    returns the sub-triangle centroids (S, 3) and their areas (S,).
    """
    out_p, out_w = [], []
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
    return np.concatenate(out_p), np.concatenate(out_w)
