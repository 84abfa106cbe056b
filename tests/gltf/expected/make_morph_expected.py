#!/usr/bin/env python3
"""Writes tests/gltf/expected/<sample>.json: what the Khronos morph samples of the shared corpus
look like at several shape-key weights, computed here from the files alone (json + struct, no
glTF library and nothing of the engine), so that the loader is compared with an independent
reading of the specification.

    python3 tests/gltf/expected/make_morph_expected.py [CORPUS]

CORPUS defaults to ../shared/corpus/assimp-gltf2 beside the repository. For each sample the
JSON holds the shape-key names (mesh.extras.targetNames, else target_<i>), the vertex and
triangle counts of the default scene, and per weight set the bounding box of the blended
positions (base + sum of w_i * delta_i, in world space: deltas turned by the node's linear part)
and a handful of sampled vertices: their position at weight 0 (to find them in the loaded part
whatever order or welding it uses) and at the weights of the set.

It also writes tests/gltf/expected/corpus.json: for the corpus files a reader must load
(CORPUS_GOOD), the triangle and vertex counts of the default scene and its bounding box.
"""
import base64
import json
import math
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))

SAMPLES = {
    "AnimatedMorphCube": "AnimatedMorphCube/glTF/AnimatedMorphCube.gltf",
    "AnimatedMorphSphere": "AnimatedMorphSphere/glTF/AnimatedMorphSphere.gltf",
    "MorphPrimitivesTest": "MorphPrimitivesTest/glTF/MorphPrimitivesTest.gltf",
    "MorphStressTest": "MorphStressTest/glTF/MorphStressTest.gltf",
    "SimpleMorph": "SimpleMorph/glTF/SimpleMorph.gltf",
}

FORMATS = {5120: "b", 5121: "B", 5122: "h", 5123: "H", 5125: "I", 5126: "f"}
SIZES = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
NORMALIZE = {5120: lambda c: max(c / 127.0, -1.0), 5121: lambda c: c / 255.0,
             5122: lambda c: max(c / 32767.0, -1.0), 5123: lambda c: c / 65535.0}
COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


class Document:
    def __init__(self, path):
        self.path = path
        with open(path, "rb") as f:
            data = f.read()
        self.buffers = []
        if data[:4] == b"glTF":  # binary glTF: JSON chunk, then the BIN chunk (buffer 0)
            json_length, = struct.unpack_from("<I", data, 12)
            self.doc = json.loads(data[20:20 + json_length])
            bin_length, = struct.unpack_from("<I", data, 20 + json_length)
            glb_bin = data[28 + json_length:28 + json_length + bin_length]
        else:
            self.doc = json.loads(data)
            glb_bin = None
        for b in self.doc.get("buffers", []):
            uri = b.get("uri")
            if uri is None:
                self.buffers.append(glb_bin)
                continue
            if uri.startswith("data:"):
                self.buffers.append(base64.b64decode(uri.split(",", 1)[1]))
            else:
                with open(os.path.join(os.path.dirname(path), uri), "rb") as f:
                    self.buffers.append(f.read())

    def _read(self, view_index, offset, count, ctype, n, normalized):
        view = self.doc["bufferViews"][view_index]
        data = self.buffers[view["buffer"]]
        size = SIZES[ctype] * n
        stride = view.get("byteStride") or size
        start = view.get("byteOffset", 0) + offset
        rows = []
        for i in range(count):
            at = start + i * stride
            row = list(struct.unpack_from("<%d%s" % (n, FORMATS[ctype]), data, at))
            if normalized and ctype in NORMALIZE:
                row = [NORMALIZE[ctype](c) for c in row]
            rows.append(row)
        return rows

    def accessor(self, index):
        acc = self.doc["accessors"][index]
        n = COMPONENTS[acc["type"]]
        ctype = acc["componentType"]
        normalized = acc.get("normalized", False)
        if "bufferView" in acc:
            rows = self._read(acc["bufferView"], acc.get("byteOffset", 0), acc["count"], ctype, n, normalized)
        else:
            rows = [[0.0] * n for _ in range(acc["count"])]
        sparse = acc.get("sparse")
        if sparse:
            ind = sparse["indices"]
            idx = self._read(ind["bufferView"], ind.get("byteOffset", 0), sparse["count"], ind["componentType"], 1, False)
            val = sparse["values"]
            vals = self._read(val["bufferView"], val.get("byteOffset", 0), sparse["count"], ctype, n, normalized)
            for (i,), v in zip(idx, vals):
                rows[i] = v
        return rows


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def node_matrix(node):
    if "matrix" in node:
        m = node["matrix"]  # column-major
        return [[m[c * 4 + r] for c in range(4)] for r in range(4)]
    t = node.get("translation", [0, 0, 0])
    x, y, z, w = node.get("rotation", [0, 0, 0, 1])
    s = node.get("scale", [1, 1, 1])
    r = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    return [[r[i][0] * s[0], r[i][1] * s[1], r[i][2] * s[2], t[i]] for i in range(3)] + [[0, 0, 0, 1]]


def apply(m, p, w):
    return [m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3] * w for i in range(3)]


def triangles(mode, indices):
    if mode == 4:
        return [indices[i:i + 3] for i in range(0, len(indices) - 2, 3)]
    if mode == 5:
        return [[indices[i], indices[i + 1 + i % 2], indices[i + 2 - i % 2]] for i in range(len(indices) - 2)]
    if mode == 6:
        return [[indices[i + 1], indices[i + 2], indices[0]] for i in range(len(indices) - 2)]
    return []


def read_sample(path):
    g = Document(path)
    doc = g.doc
    keys = []          # shape-key names in order of first appearance
    vertices = []      # (base world position, {key: world delta})
    triangle_count = 0
    file_weights = {}
    unused = [0]
    skinned = [False]

    def visit(index, parent):
        nonlocal triangle_count
        node = doc["nodes"][index]
        world = mat_mul(parent, node_matrix(node))
        skinned[0] = skinned[0] or "skin" in node
        if "mesh" in node:
            mesh = doc["meshes"][node["mesh"]]
            names = (mesh.get("extras") or {}).get("targetNames", [])
            weights = node.get("weights", mesh.get("weights", []))
            for prim in mesh["primitives"]:
                positions = g.accessor(prim["attributes"]["POSITION"])
                indices = ([r[0] for r in g.accessor(prim["indices"])] if "indices" in prim
                           else list(range(len(positions))))
                tris = triangles(prim.get("mode", 4), indices)
                triangle_count += len(tris)
                used = {i for t in tris for i in t}
                if len(used) != len(positions):
                    unused[0] += len(positions) - len(used)
                deltas = {}
                for t, target in enumerate(prim.get("targets", [])):
                    name = names[t] if t < len(names) else "target_%d" % t
                    if name not in keys:
                        keys.append(name)
                    if t < len(weights):
                        file_weights[name] = weights[t]
                    deltas[name] = g.accessor(target["POSITION"]) if "POSITION" in target else None
                for v, p in enumerate(positions):
                    moved = {k: apply(world, d[v], 0.0) for k, d in deltas.items() if d is not None}
                    vertices.append((apply(world, p, 1.0), moved))
        for child in node.get("children", []):
            visit(child, world)

    identity = [[float(i == j) for j in range(4)] for i in range(4)]
    for root in doc["scenes"][doc.get("scene", 0)]["nodes"]:
        visit(root, identity)
    read_sample.unused = unused[0]
    read_sample.skinned = skinned[0]
    return keys, vertices, triangle_count, file_weights


def blend(vertex, weights):
    base, deltas = vertex
    out = list(base)
    for k, w in weights.items():
        if k in deltas:
            for i in range(3):
                out[i] += w * deltas[k][i]
    return out


def close(a, b, eps=1e-6):
    return all(abs(x - y) <= eps * max(1.0, abs(x)) for x, y in zip(a, b))


def samples_of(vertices, keys, wanted=12):
    """Indices of vertices whose base position identifies their motion: every other vertex at the
    same place moves the same way under every key."""
    by_place = {}
    for i, (p, _) in enumerate(vertices):
        by_place.setdefault(tuple(round(c, 4) for c in p), []).append(i)
    chosen = []
    step = max(1, len(vertices) // wanted)
    for i in range(0, len(vertices), step):
        p, d = vertices[i]
        twins = by_place[tuple(round(c, 4) for c in p)]
        if all(all(close(d.get(k, [0, 0, 0]), vertices[j][1].get(k, [0, 0, 0])) for k in keys) for j in twins):
            chosen.append(i)
        if len(chosen) == wanted:
            break
    return chosen


def weight_sets(keys, file_weights):
    mixed = [0.3, -0.6, 1.2, 0.5, -1.0, 0.8, 2.0, -0.25]
    return [
        ("zero", {k: 0.0 for k in keys}),
        ("one", {k: 1.0 for k in keys}),
        ("half", {k: 0.5 for k in keys}),
        ("first_negative", {k: (-0.75 if i == 0 else 0.0) for i, k in enumerate(keys)}),
        ("last_only", {k: (1.0 if i == len(keys) - 1 else 0.0) for i, k in enumerate(keys)}),
        ("mixed", {k: mixed[i % len(mixed)] for i, k in enumerate(keys)}),
        ("file", {k: float(file_weights.get(k, 0.0)) for k in keys}),
    ]


def rounded(v):
    return [round(c, 7) for c in v]


# Files of the corpus that a reader must load, for the sweep's triangle counts and bounding boxes.
CORPUS_GOOD = [
    "BoxTextured-glTF/BoxTextured.gltf",
    "BoxTextured-glTF-Binary/BoxTextured.glb",
    "BoxTextured-glTF-Embedded/BoxTextured.gltf",
    "BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf",
    "BoxTexcoords-glTF/boxTexcoords.gltf",
    "BoxBadNormals-glTF-Binary/BoxBadNormals.glb",
    "2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
    "ClearCoat-glTF/ClearCoatTest.gltf",
    "textureTransform/TextureTransformTest.gltf",
    "issue_3269/texcoord_crash.gltf",
    "cameras/Cameras.gltf",
    "simple_skin/simple_skin.gltf",
    "simple_skin/quad_skin.glb",
    "glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf",
] + ["glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_%02d.gltf" % i for i in (4, 5, 6, 11, 12, 13, 14, 15)]


def compact(value, indent=0):
    """JSON with one line per object member or list item, lists of numbers kept on one line."""
    pad = " " * indent
    if isinstance(value, dict):
        items = ['%s "%s": %s' % (pad, k, compact(v, indent + 1).lstrip()) for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}" + ("\n" if indent == 0 else "")
    if isinstance(value, list) and value and all(isinstance(v, list) for v in value):
        return "[\n" + ",\n".join(pad + " " + json.dumps(v) for v in value) + "\n" + pad + "]"
    if isinstance(value, list) and value and any(isinstance(v, dict) for v in value):
        return "[\n" + ",\n".join(pad + " " + compact(v, indent + 1).lstrip() for v in value) + "\n" + pad + "]"
    return json.dumps(value, ensure_ascii=False)


def corpus_summary(corpus):
    """Triangles, vertices and the bounding box at weight 0 of every file in CORPUS_GOOD; the box
    is left out for skinned files (a reader may pose them) and files with unused vertices."""
    out = {}
    for relative in CORPUS_GOOD:
        path = os.path.join(corpus, relative)
        if not os.path.exists(path):
            continue
        _, vertices, triangle_count, _ = read_sample(path)
        entry = {"triangles": triangle_count, "vertices": len(vertices)}
        if vertices and not read_sample.skinned and not read_sample.unused:
            entry["bbox"] = {"min": rounded([min(v[0][i] for v in vertices) for i in range(3)]),
                             "max": rounded([max(v[0][i] for v in vertices) for i in range(3)])}
        out[relative] = entry
    with open(os.path.join(HERE, "corpus.json"), "w") as f:
        f.write(compact(out))
    print("corpus.json: %d files" % len(out))


def main():
    corpus = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "..", "shared", "corpus", "assimp-gltf2")
    for name, relative in SAMPLES.items():
        keys, vertices, triangle_count, file_weights = read_sample(os.path.join(corpus, relative))
        chosen = samples_of(vertices, keys)
        sets = []
        for set_name, weights in weight_sets(keys, file_weights):
            blended = [blend(v, weights) for v in vertices]
            lo = [min(p[i] for p in blended) for i in range(3)]
            hi = [max(p[i] for p in blended) for i in range(3)]
            sets.append({"name": set_name, "weights": weights, "bbox": {"min": rounded(lo), "max": rounded(hi)},
                         "samples": [rounded(blended[i]) for i in chosen]})
        out = {"file": relative, "shape_keys": keys, "file_weights": {k: file_weights.get(k, 0.0) for k in keys},
               "vertices": len(vertices), "triangles": triangle_count,
               "sample_base": [rounded(vertices[i][0]) for i in chosen], "weight_sets": sets}
        with open(os.path.join(HERE, name + ".json"), "w") as f:
            f.write(compact(out))
        print("%s: %d keys, %d vertices, %d triangles, %d samples" % (name, len(keys), len(vertices), triangle_count,
                                                                     len(chosen)))
    corpus_summary(corpus)


if __name__ == "__main__":
    main()
