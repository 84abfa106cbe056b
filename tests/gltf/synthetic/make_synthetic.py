#!/usr/bin/env python3
"""Writes the small synthetic glTF 2.0 fixtures of tests/gltf (one feature each).

Run from anywhere: python3 tests/gltf/synthetic/make_synthetic.py
Only the standard library is used (json, struct, base64), so the files can be regenerated on
any machine; the tests hold the expected values, worked out by hand in the comments below.
"""
import base64
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

FLOAT, BYTE, UBYTE, SHORT, USHORT, UINT = 5126, 5120, 5121, 5122, 5123, 5125
FORMATS = {FLOAT: "f", BYTE: "b", UBYTE: "B", SHORT: "h", USHORT: "H", UINT: "I"}
SIZES = {FLOAT: 4, BYTE: 1, UBYTE: 1, SHORT: 2, USHORT: 2, UINT: 4}
COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


class Gltf:
    """A glTF document with one buffer, built up view by view."""

    def __init__(self):
        self.doc = {"asset": {"version": "2.0", "generator": "tests/gltf/synthetic/make_synthetic.py"},
                    "buffers": [], "bufferViews": [], "accessors": [], "meshes": [], "nodes": [], "scenes": [],
                    "scene": 0}
        self.bin = bytearray()

    def _align(self, n=4):
        while len(self.bin) % n:
            self.bin.append(0)

    def view(self, data, stride=None, target=None):
        self._align()
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if stride:
            view["byteStride"] = stride
        if target:
            view["target"] = target
        self.bin += data
        self.doc["bufferViews"].append(view)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, values, ctype, atype, normalized=False, minmax=False, target=None):
        """Tightly packed accessor of `values` (a list of tuples, or of numbers for SCALAR)."""
        fmt = "<" + FORMATS[ctype]
        data = bytearray()
        rows = [v if isinstance(v, (tuple, list)) else (v,) for v in values]
        for row in rows:
            assert len(row) == COMPONENTS[atype]
            for c in row:
                data += struct.pack(fmt, c)
            # Vertex attributes are 4-byte aligned per element (padded rows for byte/short VEC3).
        return self.accessor_on_view(self.view(bytes(data), target=target), 0, len(rows), ctype, atype,
                                     normalized, rows if minmax else None)

    def accessor_on_view(self, view, offset, count, ctype, atype, normalized=False, rows=None):
        acc = {"bufferView": view, "byteOffset": offset, "componentType": ctype, "count": count, "type": atype}
        if normalized:
            acc["normalized"] = True
        if rows:
            n = COMPONENTS[atype]
            acc["min"] = [min(r[i] for r in rows) for i in range(n)]
            acc["max"] = [max(r[i] for r in rows) for i in range(n)]
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def padded_accessor(self, values, ctype, atype, stride, normalized=False):
        """Accessor whose elements are padded to `stride` bytes (byteStride on the view)."""
        fmt = "<" + FORMATS[ctype]
        data = bytearray()
        for row in values:
            element = b"".join(struct.pack(fmt, c) for c in row)
            data += element + b"\0" * (stride - len(element))
        return self.accessor_on_view(self.view(bytes(data), stride=stride), 0, len(values), ctype, atype, normalized)

    def positions(self, points):
        return self.accessor(points, FLOAT, "VEC3", minmax=True)

    def mesh(self, primitives, **extra):
        mesh = {"primitives": primitives}
        mesh.update(extra)
        self.doc["meshes"].append(mesh)
        return len(self.doc["meshes"]) - 1

    def node(self, **fields):
        self.doc["nodes"].append(fields)
        return len(self.doc["nodes"]) - 1

    def scene(self, nodes):
        self.doc["scenes"].append({"nodes": nodes})
        return len(self.doc["scenes"]) - 1

    def _finish(self, uri):
        self._align()
        self.doc["buffers"] = [{"byteLength": len(self.bin)}]
        if uri is not None:
            self.doc["buffers"][0]["uri"] = uri
        return json.dumps(self.doc, indent=1, sort_keys=True).encode()

    def write_data_uri(self, name, mime="application/octet-stream"):
        self._align()
        uri = "data:%s;base64,%s" % (mime, base64.b64encode(bytes(self.bin)).decode())
        write(name, self._finish(uri))

    def write_with_bin(self, name):
        binary = os.path.splitext(name)[0] + ".bin"
        text = self._finish(binary)
        write(binary, bytes(self.bin))
        write(name, text)

    def write_glb(self, name):
        text = self._finish(None)
        while len(text) % 4:
            text += b" "
        chunks = struct.pack("<II", len(text), 0x4E4F534A) + text
        chunks += struct.pack("<II", len(self.bin), 0x004E4942) + bytes(self.bin)
        write(name, struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks)


def write(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


SQUARE = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
SQUARE_INDICES = [0, 1, 2, 0, 2, 3]


def square(index_type, writer, name, mime="application/octet-stream"):
    """The unit square in z = 0, two counter-clockwise triangles seen from +Z."""
    g = Gltf()
    pos = g.positions(SQUARE)
    idx = g.accessor(SQUARE_INDICES, index_type, "SCALAR")
    g.mesh([{"attributes": {"POSITION": pos}, "indices": idx, "mode": 4}])
    g.scene([g.node(mesh=0)])
    if writer == "data":
        g.write_data_uri(name, mime)
    elif writer == "bin":
        g.write_with_bin(name)
    else:
        g.write_glb(name)


def square_nonindexed():
    g = Gltf()
    pos = g.positions([SQUARE[i] for i in SQUARE_INDICES])
    g.mesh([{"attributes": {"POSITION": pos}}])  # mode defaults to 4
    g.scene([g.node(mesh=0)])
    g.write_with_bin("square_nonindexed.gltf")


def strip():
    # Six vertices zig-zagging up x = 0 / x = 1: four triangles, every one counter-clockwise
    # from +Z when the strip's alternate winding is applied.
    g = Gltf()
    pos = g.positions([(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (0, 2, 0), (1, 2, 0)])
    g.mesh([{"attributes": {"POSITION": pos}, "mode": 5}])
    g.scene([g.node(mesh=0)])
    g.write_data_uri("strip.gltf")


def fan():
    # Indexed fan around the origin: three triangles, counter-clockwise from +Z.
    g = Gltf()
    pos = g.positions([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (-1, 1, 0)])
    idx = g.accessor([0, 1, 2, 3, 4], USHORT, "SCALAR")
    g.mesh([{"attributes": {"POSITION": pos}, "indices": idx, "mode": 6}])
    g.scene([g.node(mesh=0)])
    g.write_data_uri("fan.gltf")


def interleaved():
    # One view, byteStride 28: POSITION (3 floats) at 0, COLOR_0 (4 normalized bytes) at 12,
    # TEXCOORD_0 (2 floats) at 16, then 4 bytes of 0xFF (a NaN if read as a float) at 24.
    g = Gltf()
    colors = [(255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255), (255, 255, 255, 128)]
    uvs = [(0, 0), (1, 0), (1, 1), (0, 1)]
    data = bytearray()
    for p, c, t in zip(SQUARE, colors, uvs):
        data += struct.pack("<3f4B2f", *p, *c, *t) + b"\xff\xff\xff\xff"
    view = g.view(bytes(data), stride=28, target=34962)
    pos = g.accessor_on_view(view, 0, 4, FLOAT, "VEC3", rows=SQUARE)
    col = g.accessor_on_view(view, 12, 4, UBYTE, "VEC4", normalized=True)
    uv = g.accessor_on_view(view, 16, 4, FLOAT, "VEC2")
    idx = g.accessor(SQUARE_INDICES, UBYTE, "SCALAR")
    g.mesh([{"attributes": {"POSITION": pos, "COLOR_0": col, "TEXCOORD_0": uv}, "indices": idx}])
    g.scene([g.node(mesh=0)])
    g.write_data_uri("interleaved.gltf")


def sparse():
    # Mesh 0: the square, with a sparse accessor on a bufferView that replaces vertex 1 by
    # (1, 0, 5) and vertex 3 by (0, 1, 7).
    # Mesh 1: three vertices without a bufferView (all zero) of which a sparse accessor sets
    # vertex 1 to (3, 0, 0) and vertex 2 to (3, 1, 0): the triangle (0,0,0) (3,0,0) (3,1,0).
    g = Gltf()
    base = g.positions(SQUARE)
    sidx = g.view(struct.pack("<2B", 1, 3))
    sval = g.view(struct.pack("<6f", 1, 0, 5, 0, 1, 7))
    g.doc["accessors"][base]["sparse"] = {"count": 2, "indices": {"bufferView": sidx, "componentType": UBYTE},
                                          "values": {"bufferView": sval}}
    g.doc["accessors"][base]["max"] = [1, 1, 7]
    idx = g.accessor(SQUARE_INDICES, USHORT, "SCALAR")
    g.mesh([{"attributes": {"POSITION": base}, "indices": idx}])
    sidx2 = g.view(struct.pack("<2H", 1, 2))
    sval2 = g.view(struct.pack("<6f", 3, 0, 0, 3, 1, 0))
    g.doc["accessors"].append({"componentType": FLOAT, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [3, 1, 0],
                               "sparse": {"count": 2, "indices": {"bufferView": sidx2, "componentType": USHORT},
                                          "values": {"bufferView": sval2}}})
    g.mesh([{"attributes": {"POSITION": len(g.doc["accessors"]) - 1}}])
    g.scene([g.node(mesh=0), g.node(mesh=1)])
    g.write_data_uri("sparse.gltf")


def quantized():
    # KHR_mesh_quantization, required.
    # Mesh 0: POSITION normalized SHORT: (0,0,0) (32767,0,0) (32767,32767,0) (-32768,32767,0)
    #   → (0,0,0) (1,0,0) (1,1,0) (-1,1,0) (−32768 clamps to −1); NORMAL normalized BYTE
    #   (0,0,127) → (0,0,1), elements padded to 4 bytes; COLOR_0 normalized UNSIGNED_SHORT VEC3
    #   65535/0/0, 0/65535/0, 0/0/65535, 65535/65535/65535 → alpha 1.
    # Mesh 1: POSITION UNSIGNED_SHORT, not normalized: (100,0,0) (200,0,0) (200,100,0), under a
    #   node scaled by 0.01 and moved by (0,0,2) → (1,0,2) (2,0,2) (2,1,2); NORMAL normalized
    #   SHORT (0,0,32767).
    g = Gltf()
    g.doc["extensionsUsed"] = ["KHR_mesh_quantization"]
    g.doc["extensionsRequired"] = ["KHR_mesh_quantization"]
    qpos = [(0, 0, 0), (32767, 0, 0), (32767, 32767, 0), (-32768, 32767, 0)]
    pos = g.padded_accessor(qpos, SHORT, "VEC3", 8, normalized=True)
    g.doc["accessors"][pos]["min"] = [-32768, 0, 0]
    g.doc["accessors"][pos]["max"] = [32767, 32767, 0]
    nrm = g.padded_accessor([(0, 0, 127)] * 4, BYTE, "VEC3", 4, normalized=True)
    col = g.padded_accessor([(65535, 0, 0), (0, 65535, 0), (0, 0, 65535), (65535, 65535, 65535)], USHORT, "VEC3", 8,
                            normalized=True)
    idx = g.accessor(SQUARE_INDICES, USHORT, "SCALAR")
    g.mesh([{"attributes": {"POSITION": pos, "NORMAL": nrm, "COLOR_0": col}, "indices": idx}])
    qpos2 = [(100, 0, 0), (200, 0, 0), (200, 100, 0)]
    pos2 = g.padded_accessor(qpos2, USHORT, "VEC3", 8)
    g.doc["accessors"][pos2]["min"] = [100, 0, 0]
    g.doc["accessors"][pos2]["max"] = [200, 100, 0]
    nrm2 = g.padded_accessor([(0, 0, 32767)] * 3, SHORT, "VEC3", 8, normalized=True)
    g.mesh([{"attributes": {"POSITION": pos2, "NORMAL": nrm2}}])
    g.scene([g.node(mesh=0), g.node(mesh=1, scale=[0.01, 0.01, 0.01], translation=[0, 0, 2])])
    g.write_data_uri("quantized.gltf")


def colors():
    # One mesh, two primitives: a triangle with COLOR_0 as float VEC3 (alpha becomes 1) and a
    # triangle moved by x + 2 with COLOR_0 as float VEC4. glTF colours are linear; a Part holds
    # them as authored (sRGB), so the reader converts RGB and keeps alpha.
    g = Gltf()
    pos0 = g.positions([(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    col0 = g.accessor([(0.25, 0.5, 0.75), (1, 0, 0), (0, 1, 0)], FLOAT, "VEC3")
    pos1 = g.positions([(2, 0, 0), (3, 0, 0), (2, 1, 0)])
    col1 = g.accessor([(0.1, 0.2, 0.3, 0.4), (0, 0, 1, 0.5), (1, 1, 1, 1)], FLOAT, "VEC4")
    g.mesh([{"attributes": {"POSITION": pos0, "COLOR_0": col0}},
            {"attributes": {"POSITION": pos1, "COLOR_0": col1}}])
    g.scene([g.node(mesh=0)])
    g.write_glb("colors.glb")


TETRA = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
# Faces counter-clockwise seen from outside (normals away from the centroid (¼,¼,¼)).
TETRA_FACES = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def transforms():
    # Mesh 0: the triangle (0,0,0) (1,0,0) (0,1,0), counter-clockwise from +Z.
    # Mesh 1: a closed tetrahedron with flat NORMALs (12 vertices, not indexed).
    # Scene 0 (the default):
    #   node 0: translation (10,0,0), rotation 90° about +Y, scale 2; child node 1 at (0,1,0)
    #           with mesh 0 → (10,2,0) (10,2,−2) (10,4,0), normal +X
    #   node 2: matrix, scale y by 3, translate (0,0,5), mesh 0 → (0,0,5) (1,0,5) (0,3,5), +Z
    #   node 3: scale (−1,1,1), mesh 0 → (0,0,0) (−1,0,0) (0,1,0); mirrored, so the winding is
    #           flipped and the face still faces +Z
    #   node 4: scale (−1,1,1), translation (0,0,−10), tetrahedron
    #   node 5: matrix mirroring z, translation (0,0,20), tetrahedron
    #   node 6: scale (−1,1,1), translation (0,10,0); child node 7: scale (1,−1,1), tetrahedron
    #           (two mirrors: no flip)
    #   node 8: scale (1,2,0.5), translation (0,−10,0), tetrahedron (non-uniform: normals need
    #           the inverse transpose)
    # Scene 1: node 9, mesh 0 at (100,0,0) — not the default scene, so not read.
    g = Gltf()
    pos = g.positions([(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    g.mesh([{"attributes": {"POSITION": pos}}])
    corners, normals = [], []
    for face in TETRA_FACES:
        a, b, c = (TETRA[i] for i in face)
        u = [b[k] - a[k] for k in range(3)]
        v = [c[k] - a[k] for k in range(3)]
        n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        length = math.sqrt(sum(x * x for x in n))
        n = [x / length for x in n]
        corners += [a, b, c]
        normals += [tuple(n)] * 3
    tpos = g.positions(corners)
    tnrm = g.accessor(normals, FLOAT, "VEC3")
    g.mesh([{"attributes": {"POSITION": tpos, "NORMAL": tnrm}}])
    s = math.sqrt(0.5)
    g.node(translation=[10, 0, 0], rotation=[0, s, 0, s], scale=[2, 2, 2], children=[1])
    g.node(mesh=0, translation=[0, 1, 0])
    g.node(mesh=0, matrix=[1, 0, 0, 0, 0, 3, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1])
    g.node(mesh=0, scale=[-1, 1, 1])
    g.node(mesh=1, scale=[-1, 1, 1], translation=[0, 0, -10])
    g.node(mesh=1, matrix=[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 20, 1])
    g.node(scale=[-1, 1, 1], translation=[0, 10, 0], children=[7])
    g.node(mesh=1, scale=[1, -1, 1])
    g.node(mesh=1, scale=[1, 2, 0.5], translation=[0, -10, 0])
    g.node(mesh=0, translation=[100, 0, 0])
    g.scene([0, 2, 3, 4, 5, 6, 8])
    g.scene([9])
    g.write_with_bin("transforms.gltf")


def morph():
    # Mesh "body": the square under a node at (0,0,1) scaled by 2 → (0,0,1) (2,0,1) (2,2,1) (0,2,1).
    #   target 0 "Long": vertices 1 and 2 by (1,0,0) (world: (2,0,0));
    #   target 1 "Tall": vertices 2 and 3 by (0,1,0) (world: (0,2,0)); file weights 0.25, 0.5.
    # Mesh "wheel": the triangle (0,0,0) (1,0,0) (0,1,0) under a node at (5,0,0); its one target,
    #   also named "Long" (so the same key), moves vertex 0 by (0,0,−1); file weight 0.25.
    # Mesh "flap": the same triangle under a node at (0,5,0); one target without a name
    #   ("target_0"), a sparse accessor without a bufferView moving vertex 2 by (0,0,1);
    #   file weight 0.75.
    g = Gltf()
    pos = g.positions(SQUARE)
    idx = g.accessor(SQUARE_INDICES, USHORT, "SCALAR")
    long_ = g.accessor([(0, 0, 0), (1, 0, 0), (1, 0, 0), (0, 0, 0)], FLOAT, "VEC3", minmax=True)
    tall = g.accessor([(0, 0, 0), (0, 0, 0), (0, 1, 0), (0, 1, 0)], FLOAT, "VEC3", minmax=True)
    g.mesh([{"attributes": {"POSITION": pos}, "indices": idx, "targets": [{"POSITION": long_}, {"POSITION": tall}]}],
           name="body", weights=[0.25, 0.5], extras={"targetNames": ["Long", "Tall"]})
    tri = g.positions([(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    down = g.accessor([(0, 0, -1), (0, 0, 0), (0, 0, 0)], FLOAT, "VEC3", minmax=True)
    g.mesh([{"attributes": {"POSITION": tri}, "targets": [{"POSITION": down}]}], name="wheel", weights=[0.25],
           extras={"targetNames": ["Long"]})
    sidx = g.view(struct.pack("<B3x", 2))
    sval = g.view(struct.pack("<3f", 0, 0, 1))
    g.doc["accessors"].append({"componentType": FLOAT, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [0, 0, 1],
                               "sparse": {"count": 1, "indices": {"bufferView": sidx, "componentType": UBYTE},
                                          "values": {"bufferView": sval}}})
    up = len(g.doc["accessors"]) - 1
    g.mesh([{"attributes": {"POSITION": tri}, "targets": [{"POSITION": up}]}], name="flap", weights=[0.75])
    g.scene([g.node(mesh=0, name="body", translation=[0, 0, 1], scale=[2, 2, 2]),
             g.node(mesh=1, name="wheel", translation=[5, 0, 0]),
             g.node(mesh=2, name="flap", translation=[0, 5, 0])])
    g.write_glb("morph.glb")


def anchors():
    # Mesh "body" under a node at (0,0,3): six vertices (0,0,0) (1,0,0) (2,0,0) (0,1,0) (1,1,0)
    # (2,1,0), four triangles.
    #   COLOR_0 (paint layer, float VEC4, linear as glTF colours are): vertex i is (i/5, 0.5, 1 − i/5, 1).
    #   _WHEEL_FL (float VEC4): white at vertices 2 and 5 → anchor "wheel_fl" at (2, 0.5, 3).
    #   _EXHAUST_PIPE (normalized UNSIGNED_SHORT VEC4): white at 0 and 3, linear grey 0.3 at 4
    #     (sRGB 0.58: counts, luminance ≥ 0.5), linear grey 0.15 at 1 (sRGB 0.42: does not)
    #     → "exhaust_pipe" at (1/3, 2/3, 3).
    #   _BEND: a float SCALAR custom attribute, not a colour layer: no anchor.
    #   target "Long" moves vertices 2 and 5 by (1,0,0): "wheel_fl" at Long = 1 is (3, 0.5, 3).
    # Nodes without a mesh: "exhaust" at (0,0.5,−3); "mount", a child of the mesh node at
    # (1,0,0) → (1,0,3). "camera" holds a camera: not an anchor.
    g = Gltf()
    pts = [(0, 0, 0), (1, 0, 0), (2, 0, 0), (0, 1, 0), (1, 1, 0), (2, 1, 0)]
    pos = g.positions(pts)
    idx = g.accessor([0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4], USHORT, "SCALAR")
    paint = g.accessor([(i / 5, 0.5, 1 - i / 5, 1) for i in range(6)], FLOAT, "VEC4")
    white, black = (1, 1, 1, 1), (0, 0, 0, 1)
    wheel = g.accessor([black, black, white, black, black, white], FLOAT, "VEC4")
    u = 65535
    light, dark = round(0.3 * u), round(0.15 * u)
    exhaust = g.accessor([(u, u, u, u), (dark, dark, dark, u), (0, 0, 0, u), (u, u, u, u), (light, light, light, u),
                          (0, 0, 0, u)],
                         USHORT, "VEC4", normalized=True)
    bend = g.accessor([1.0] * 6, FLOAT, "SCALAR")
    long_ = g.accessor([(0, 0, 0), (0, 0, 0), (1, 0, 0), (0, 0, 0), (0, 0, 0), (1, 0, 0)], FLOAT, "VEC3", minmax=True)
    g.mesh([{"attributes": {"POSITION": pos, "COLOR_0": paint, "_WHEEL_FL": wheel, "_EXHAUST_PIPE": exhaust,
                            "_BEND": bend},
             "indices": idx, "targets": [{"POSITION": long_}]}],
           name="body", extras={"targetNames": ["Long"]})
    g.doc["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}]
    g.node(mesh=0, name="body", translation=[0, 0, 3], children=[1])
    g.node(name="mount", translation=[1, 0, 0])
    g.node(name="exhaust", translation=[0, 0.5, -3])
    g.node(name="camera", camera=0, translation=[0, 4, 0])
    g.scene([0, 2, 3])
    g.write_glb("anchors.glb")


def main():
    square(UBYTE, "data", "square_u8.gltf")
    square(USHORT, "data", "square_u16.gltf", "application/gltf-buffer")
    square(UINT, "glb", "square_u32.glb")
    square_nonindexed()
    strip()
    fan()
    interleaved()
    sparse()
    quantized()
    colors()
    transforms()
    morph()
    anchors()


if __name__ == "__main__":
    main()
