"""A recorded episode (``media.episode.Recording``) as a glTF 2.0 binary (.glb), written and read with pygltflib.

What the file holds:

- one node per MuJoCo body, in MuJoCo's tree (``world`` the scene's root; the creature's parts under it; the
  ``goal`` marker, MuJoCo's goal body with its disc and pole, at the goal), each named as its body;
- on each body's node one mesh: its visible geoms (capsules, spheres, cylinders, ellipsoids, boxes, meshes: the
  tapered parts' hulls) at their sizes, one primitive per geom with its colour (MuJoCo's rgba taken as sRGB);
  invisible geoms (alpha 0: a segmented body's folded parts) are left out, so those nodes carry no mesh;
  the world's own geoms (floor, walls) are left out too;
- one animation, ``walk``: a translation and a rotation channel for every node but the root, one key per
  frame (reset, then each control step), linear interpolation; each node's rest transform is frame 0.

Axes and units: glTF is Y-up and in metres; MuJoCo is Z-up in metres, so a point (x, y, z) is written
(x, z, -y) and a quaternion's vector part turns the same way (a rotation of -90 deg about x).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

#: Segments around a revolved shape, and rings per quarter circle of a capsule's or sphere's cap.
SEGMENTS, CAP_RINGS = 24, 6

# MuJoCo's geom types (mjtGeom) drawn here; planes and heightfields (the world's floor) are not.
_SPHERE, _CAPSULE, _ELLIPSOID, _CYLINDER, _BOX, _MESH = 2, 3, 4, 5, 6, 7


# --------------------------------------------------------------------------- axes

def to_y_up(v: np.ndarray) -> np.ndarray:
    """Points or vectors (..., 3) from MuJoCo's Z-up frame to glTF's Y-up one: (x, y, z) -> (x, z, -y)."""
    v = np.asarray(v)
    return np.stack([v[..., 0], v[..., 2], -v[..., 1]], axis=-1)


def from_y_up(v: np.ndarray) -> np.ndarray:
    """The inverse of ``to_y_up``: (x, y, z) -> (x, -z, y)."""
    v = np.asarray(v)
    return np.stack([v[..., 0], -v[..., 2], v[..., 1]], axis=-1)


def quat_to_gltf(q_wxyz: np.ndarray) -> np.ndarray:
    """MuJoCo quaternions (..., 4) w, x, y, z (Z-up) -> glTF's x, y, z, w (Y-up)."""
    q = np.asarray(q_wxyz)
    return np.concatenate([to_y_up(q[..., 1:4]), q[..., 0:1]], axis=-1)


def quat_from_gltf(q_xyzw: np.ndarray) -> np.ndarray:
    """glTF quaternions (..., 4) x, y, z, w (Y-up) -> MuJoCo's w, x, y, z (Z-up)."""
    q = np.asarray(q_xyzw)
    return np.concatenate([q[..., 3:4], from_y_up(q[..., 0:3])], axis=-1)


def quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton products (..., 4) of w, x, y, z quaternions."""
    aw, ax, ay, az = np.moveaxis(np.asarray(a), -1, 0)
    bw, bx, by, bz = np.moveaxis(np.asarray(b), -1, 0)
    return np.stack([aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw], axis=-1)


def quat_conj(q: np.ndarray) -> np.ndarray:
    return np.asarray(q) * np.array([1.0, -1.0, -1.0, -1.0])


def quat_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """v (..., 3) turned by unit quaternions q (..., 4) w, x, y, z."""
    qv = np.concatenate([np.zeros(np.shape(v)[:-1] + (1,)), v], axis=-1)
    return quat_mul(quat_mul(q, qv), quat_conj(q))[..., 1:4]


def quat_angle_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The angle (deg) of the rotation between unit quaternions a and b (..., 4), either sign."""
    d = np.abs(np.sum(np.asarray(a) * np.asarray(b), axis=-1))
    return np.degrees(2.0 * np.arccos(np.clip(d, 0.0, 1.0)))


def local_poses(xpos: np.ndarray, xquat: np.ndarray, parent: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World poses (frames, nbody, 3 / 4) -> each body's pose in its parent's frame (the root's is its world pose)."""
    pos, quat = xpos.copy(), xquat.copy()
    for b in range(1, xpos.shape[1]):
        p = parent[b]
        inv = quat_conj(xquat[:, p])
        pos[:, b] = quat_rotate(inv, xpos[:, b] - xpos[:, p])
        quat[:, b] = quat_mul(inv, xquat[:, b])
    quat /= np.linalg.norm(quat, axis=-1, keepdims=True)
    # Neighbouring keys in one hemisphere: linear interpolation between them then takes the short way.
    for k in range(1, quat.shape[0]):
        flip = np.sum(quat[k] * quat[k - 1], axis=-1) < 0
        quat[k, flip] *= -1
    return pos, quat


# --------------------------------------------------------------------------- shapes

def _revolve(profile: list[tuple[float, float, float, float]]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A surface of revolution about z from a profile of (rho, z, normal_rho, normal_z), bottom to top.
    Points on the axis (rho 0) become one vertex, fanned, so no triangle is degenerate."""
    ang = np.linspace(0.0, 2 * math.pi, SEGMENTS, endpoint=False)
    c, s = np.cos(ang), np.sin(ang)
    verts, norms, rings = [], [], []
    for rho, z, nr, nz in profile:
        start = len(verts)
        if rho == 0.0:
            verts.append((0.0, 0.0, z))
            norms.append((0.0, 0.0, nz))
            rings.append([start] * SEGMENTS)
        else:
            verts += [(rho * ci, rho * si, z) for ci, si in zip(c, s)]
            norms += [(nr * ci, nr * si, nz) for ci, si in zip(c, s)]
            rings.append(list(range(start, start + SEGMENTS)))
    tris = []
    for a, b in zip(rings[:-1], rings[1:]):
        for j in range(SEGMENTS):
            k = (j + 1) % SEGMENTS
            for t in ((a[j], a[k], b[k]), (a[j], b[k], b[j])):
                if len(set(t)) == 3:
                    tris.append(t)
    return np.array(verts), np.array(norms), np.array(tris)


def _capsule(r: float, h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A capsule along z: radius r, half-length h of its cylinder (h 0: a sphere)."""
    prof = []
    for i in range(CAP_RINGS + 1):  # bottom cap, pole to equator
        a = -math.pi / 2 + (math.pi / 2) * i / CAP_RINGS
        prof.append((r * math.cos(a) if i else 0.0, -h + r * math.sin(a), math.cos(a), math.sin(a)))
    for i in range(CAP_RINGS + 1):  # top cap, equator to pole
        a = (math.pi / 2) * i / CAP_RINGS
        if h == 0.0 and i == 0:
            continue  # a sphere: the equator is already there
        prof.append((r * math.cos(a) if i < CAP_RINGS else 0.0, h + r * math.sin(a), math.cos(a), math.sin(a)))
    return _revolve(prof)


def _cylinder(r: float, h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A closed cylinder along z: radius r, half-height h; its flat ends have their own normals."""
    return _revolve([(0.0, -h, 0.0, -1.0), (r, -h, 0.0, -1.0), (r, -h, 1.0, 0.0), (r, h, 1.0, 0.0),
                     (r, h, 0.0, 1.0), (0.0, h, 0.0, 1.0)])


def _box(half: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    verts, norms, tris = [], [], []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            n = np.zeros(3)
            n[axis] = sign
            u, w = np.eye(3)[(axis + 1) % 3], np.eye(3)[(axis + 2) % 3]
            base = len(verts)
            for du, dw in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                verts.append((n + du * u + dw * w) * half)
                norms.append(n)
            tris += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return np.array(verts), np.array(norms), np.array(tris)


def _mesh(model, mesh_id: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A MuJoCo mesh's triangles, each with its own three vertices and the face's normal (flat shading)."""
    va, nv = model.mesh_vertadr[mesh_id], model.mesh_vertnum[mesh_id]
    fa, nf = model.mesh_faceadr[mesh_id], model.mesh_facenum[mesh_id]
    v = np.asarray(model.mesh_vert[va:va + nv], np.float64)
    f = np.asarray(model.mesh_face[fa:fa + nf])
    tri = v[f]  # (nf, 3, 3)
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    return tri.reshape(-1, 3), np.repeat(n, 3, axis=0), np.arange(3 * nf).reshape(-1, 3)


def geom_shape(model, g: int) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """(vertices, normals, triangles) of geom g in its body's frame (MuJoCo axes); None for a type not drawn."""
    t, size = int(model.geom_type[g]), np.asarray(model.geom_size[g], np.float64)
    if t == _CAPSULE:
        v, n, f = _capsule(size[0], size[1])
    elif t == _SPHERE:
        v, n, f = _capsule(size[0], 0.0)
    elif t == _ELLIPSOID:
        v, n, f = _capsule(1.0, 0.0)
        v, n = v * size, n / size
        n /= np.linalg.norm(n, axis=1, keepdims=True)
    elif t == _CYLINDER:
        v, n, f = _cylinder(size[0], size[1])
    elif t == _BOX:
        v, n, f = _box(size)
    elif t == _MESH and model.geom_dataid[g] >= 0:
        v, n, f = _mesh(model, int(model.geom_dataid[g]))
    else:
        return None
    q, p = np.asarray(model.geom_quat[g], np.float64), np.asarray(model.geom_pos[g], np.float64)
    v = quat_rotate(np.broadcast_to(q, (len(v), 4)), v) + p
    n = quat_rotate(np.broadcast_to(q, (len(n), 4)), n)
    # Counter-clockwise seen from outside, as glTF's front faces are.
    tri = v[f]
    out = np.einsum("ij,ij->i", np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), n[f].sum(axis=1)) < 0
    f = np.where(out[:, None], f[:, ::-1], f)
    return v, n, f


def geom_rgba(model, g: int) -> np.ndarray:
    """The geom's colour: its material's where it has one and its own rgba is MuJoCo's default."""
    rgba = np.asarray(model.geom_rgba[g], np.float64)
    m = int(model.geom_matid[g])
    if m >= 0 and np.allclose(rgba, (0.5, 0.5, 0.5, 1.0)):
        rgba = np.asarray(model.mat_rgba[m], np.float64)
    return rgba


def _srgb_to_linear(c: np.ndarray) -> np.ndarray:
    """glTF's baseColorFactor is linear; MuJoCo's rgba is drawn as given, i.e. sRGB on screen."""
    c = np.asarray(c, np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


# --------------------------------------------------------------------------- writing

def body_names(model) -> list[str]:
    import mujoco

    return [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b) or f"body{b}" for b in range(model.nbody)]


class _Packer:
    """The document's binary blob with its bufferViews, accessors and materials, filled as parts are added."""

    def __init__(self, gl):
        self.gl = gl
        self.blob = bytearray()
        self.views: list = []
        self.accessors: list = []
        self.materials: list = []
        self._mat_of: dict[tuple, int] = {}

    def add(self, arr: np.ndarray, kind: str, *, target: int | None = None, bounds: bool = False) -> int:
        """One accessor over its own bufferView (4-byte aligned) in the blob; its index."""
        gl, blob = self.gl, self.blob
        a = np.ascontiguousarray(arr)
        while len(blob) % 4:
            blob.append(0)
        self.views.append(gl.BufferView(buffer=0, byteOffset=len(blob), byteLength=a.nbytes, target=target))
        blob.extend(a.tobytes())
        ctype = {np.dtype(np.float32): gl.FLOAT, np.dtype(np.uint32): gl.UNSIGNED_INT,
                 np.dtype(np.uint16): gl.UNSIGNED_SHORT}[a.dtype]
        flat = a.reshape(a.shape[0], -1)
        acc = gl.Accessor(bufferView=len(self.views) - 1, byteOffset=0, componentType=ctype, count=a.shape[0],
                          type=kind)
        if bounds:
            acc.min = [float(x) for x in flat.min(axis=0)]
            acc.max = [float(x) for x in flat.max(axis=0)]
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def material(self, rgba: np.ndarray) -> int:
        """The index of the material of colour ``rgba`` (sRGB), one per distinct colour."""
        gl = self.gl
        key = tuple(np.round(rgba, 4))
        if key not in self._mat_of:
            lin = [float(x) for x in _srgb_to_linear(rgba[:3])] + [float(rgba[3])]
            self.materials.append(gl.Material(
                name=f"rgba {key[0]:g} {key[1]:g} {key[2]:g} {key[3]:g}",
                pbrMetallicRoughness=gl.PbrMetallicRoughness(baseColorFactor=lin, metallicFactor=0.0,
                                                             roughnessFactor=0.8),
                alphaMode=gl.BLEND if rgba[3] < 1.0 else gl.OPAQUE))
            self._mat_of[key] = len(self.materials) - 1
        return self._mat_of[key]


def _meshes(model, names: list[str], pk: _Packer) -> tuple[list, dict[int, int]]:
    """The bodies' meshes: a body's visible geoms, each a primitive, in the body's frame (Y-up); and which
    mesh each body has."""
    gl = pk.gl
    meshes: list = []
    mesh_of: dict[int, int] = {}
    for b in range(1, model.nbody):
        prims = []
        for g in np.flatnonzero(np.asarray(model.geom_bodyid) == b):
            rgba = geom_rgba(model, int(g))
            if rgba[3] <= 0.0:
                continue  # invisible (a folded part): left out
            shape = geom_shape(model, int(g))
            if shape is None:
                continue
            v, n, f = shape
            idx = f.astype(np.uint16 if len(v) < 65535 else np.uint32).reshape(-1)
            prims.append(gl.Primitive(
                attributes=gl.Attributes(POSITION=pk.add(to_y_up(v).astype(np.float32), gl.VEC3,
                                                         target=gl.ARRAY_BUFFER, bounds=True),
                                         NORMAL=pk.add(to_y_up(n).astype(np.float32), gl.VEC3,
                                                       target=gl.ARRAY_BUFFER)),
                indices=pk.add(idx, gl.SCALAR, target=gl.ELEMENT_ARRAY_BUFFER),
                material=pk.material(rgba), mode=gl.TRIANGLES))
        if prims:
            meshes.append(gl.Mesh(name=names[b], primitives=prims))
            mesh_of[b] = len(meshes) - 1
    return meshes, mesh_of


def _animation(rec, model, tpos: np.ndarray, tquat: np.ndarray, pk: _Packer):
    """One shared time input, a translation and a rotation channel per node but the root."""
    gl = pk.gl
    times = pk.add(rec.times.astype(np.float32), gl.SCALAR, bounds=True)
    samplers, channels = [], []
    for b in range(1, model.nbody):
        for path, data, kind in (("translation", tpos[:, b], gl.VEC3), ("rotation", tquat[:, b], gl.VEC4)):
            samplers.append(gl.AnimationSampler(input=times, output=pk.add(data, kind), interpolation=gl.ANIM_LINEAR))
            channels.append(gl.AnimationChannel(sampler=len(samplers) - 1,
                                                target=gl.AnimationChannelTarget(node=b, path=path)))
    return gl.Animation(name="walk", samplers=samplers, channels=channels)


def build(rec, *, extras: dict[str, Any] | None = None):
    """The ``pygltflib.GLTF2`` of recording `rec` (module docstring), its binary blob attached."""
    import pygltflib as gl

    model = rec.model
    names = body_names(model)
    parent = np.asarray(model.body_parentid)
    pk = _Packer(gl)
    meshes, mesh_of = _meshes(model, names, pk)

    # The nodes, one per body, in MuJoCo's tree; rest transform = frame 0.
    lpos, lquat = local_poses(rec.xpos, rec.xquat, parent)
    tpos = to_y_up(lpos).astype(np.float32)
    tquat = quat_to_gltf(lquat).astype(np.float32)
    tquat /= np.linalg.norm(tquat, axis=-1, keepdims=True)
    nodes = []
    for b in range(model.nbody):
        kids = [c for c in range(1, model.nbody) if parent[c] == b and c != b]
        node = gl.Node(name=names[b], children=kids, mesh=mesh_of.get(b))
        if b:
            node.translation = [float(x) for x in tpos[0, b]]
            node.rotation = [float(x) for x in tquat[0, b]]
        nodes.append(node)

    animation = _animation(rec, model, tpos, tquat, pk)
    doc = gl.GLTF2(
        asset=gl.Asset(version="2.0", generator=f"gaitforge (pygltflib {gl.__version__})"),
        scene=0, scenes=[gl.Scene(name="episode", nodes=[0])], nodes=nodes, meshes=meshes, materials=pk.materials,
        accessors=pk.accessors, bufferViews=pk.views, buffers=[gl.Buffer(byteLength=len(pk.blob))],
        animations=[animation])
    doc.scenes[0].extras = {"gaitforge": {"control_dt_s": rec.dt, "frames": int(len(rec.times)),
                                          "outcome": rec.outcome, "return": round(rec.ret, 6),
                                          "goal_m_z_up": [float(x) for x in rec.goal],
                                          "goal_radius_m": rec.goal_radius, **(extras or {})}}
    doc.set_binary_blob(bytes(pk.blob))
    return doc


def write_glb(rec, path: str | Path, *, extras: dict[str, Any] | None = None) -> Path:
    """Write recording `rec` to `path` as .glb; returns the path."""
    doc = build(rec, extras=extras)
    doc.save_binary(str(path))
    return Path(path)


def glb_bytes(rec, *, extras: dict[str, Any] | None = None) -> bytes:
    """The .glb file's bytes (for embedding in a page)."""
    return b"".join(build(rec, extras=extras).save_to_bytes())


# --------------------------------------------------------------------------- reading back

def _read_accessor(doc, index: int) -> np.ndarray:
    import pygltflib as gl

    acc = doc.accessors[index]
    view = doc.bufferViews[acc.bufferView]
    dtype = {gl.FLOAT: np.float32, gl.UNSIGNED_INT: np.uint32, gl.UNSIGNED_SHORT: np.uint16}[acc.componentType]
    width = {gl.SCALAR: 1, gl.VEC3: 3, gl.VEC4: 4}[acc.type]
    blob = doc.binary_blob()
    start = (view.byteOffset or 0) + (acc.byteOffset or 0)
    a = np.frombuffer(blob, dtype=dtype, count=acc.count * width, offset=start)
    return a.reshape(acc.count, width) if width > 1 else a


def played_world_poses(path: str | Path) -> tuple[list[str], np.ndarray, np.ndarray, np.ndarray]:
    """Read a .glb back with pygltflib and play its first animation at its keys: (node names, times (K,),
    world positions (K, nodes, 3) m and orientations (K, nodes, 4) w, x, y, z), in MuJoCo's Z-up frame."""
    import pygltflib as gl

    doc = gl.GLTF2().load_binary(str(path))
    n = len(doc.nodes)
    anim = doc.animations[0]
    times = _read_accessor(doc, anim.samplers[0].input).astype(np.float64)
    k = len(times)
    lpos = np.array([[node.translation or [0.0, 0.0, 0.0]] * k for node in doc.nodes], np.float64).transpose(1, 0, 2)
    lrot = np.array([[node.rotation or [0.0, 0.0, 0.0, 1.0]] * k for node in doc.nodes], np.float64).transpose(1, 0, 2)
    for ch in anim.channels:
        s = anim.samplers[ch.sampler]
        t = _read_accessor(doc, s.input)
        assert np.array_equal(t, times.astype(np.float32)), "one time input for every channel"
        out = _read_accessor(doc, s.output).astype(np.float64)
        (lpos if ch.target.path == "translation" else lrot)[:, ch.target.node] = out
    parent = np.full(n, -1)
    for i, node in enumerate(doc.nodes):
        for c in node.children or []:
            parent[c] = i
    # World transforms, parents first (glTF's Y-up), then into MuJoCo's frame.
    lq = np.concatenate([lrot[..., 3:4], lrot[..., 0:3]], axis=-1)  # w, x, y, z in glTF's axes
    wpos, wq = np.zeros_like(lpos), np.zeros_like(lq)
    order, done = [], set()
    while len(order) < n:
        for i in range(n):
            if i not in done and (parent[i] < 0 or parent[i] in done):
                order.append(i)
                done.add(i)
    for i in order:
        if parent[i] < 0:
            wpos[:, i], wq[:, i] = lpos[:, i], lq[:, i]
        else:
            p = parent[i]
            wpos[:, i] = wpos[:, p] + quat_rotate(wq[:, p], lpos[:, i])
            wq[:, i] = quat_mul(wq[:, p], lq[:, i])
    wq /= np.linalg.norm(wq, axis=-1, keepdims=True)
    zq = np.concatenate([wq[..., 0:1], from_y_up(wq[..., 1:4])], axis=-1)
    return [node.name for node in doc.nodes], times, from_y_up(wpos), zq
