"""Checks that every part's .glb says what its .dae says (plain Python 3, no Blender needed):

    python3 examples/parts/check_glb_parts.py [folder or PART.glb ...]

For each <name>.glb beside a <name>.dae: COLOR_0 is there and holds the .dae's paint layer
(COLOR_0 = srgb_to_linear(dae colour), to 1/255); the custom attributes `_NAME` are exactly the
.dae's other colour sets; mesh.extras.targetNames are the .dae's morph targets in order; the
anchors (mean of the distinct positions white in the layer, luminance >= 0.5, weights 0) agree;
the materials (one primitive each) are the .dae's; no morph normals, no animations. Prints one line per part and exits 1 on any difference.
"""
import json
import os
import struct
import sys
import xml.etree.ElementTree as ET

NS = "{http://www.collada.org/2005/11/COLLADASchema}"
_TYPES = {5120: ("b", 1, 127), 5121: ("B", 1, 255), 5122: ("h", 2, 32767), 5123: ("H", 2, 65535),
          5125: ("I", 4, None), 5126: ("f", 4, None)}
_SIZES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


def srgb_to_linear(c):
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def linear_to_srgb(c):
    return c * 12.92 if c <= 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055


def luminance(c):
    return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]


def read_glb(path):
    data = open(path, "rb").read()
    if data[:4] != b"glTF":
        raise ValueError(f"{path}: not a GLB file")
    length = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + length])
    off = 20 + length
    binary = b""
    if off < len(data):
        n, kind = struct.unpack_from("<II", data, off)
        if kind == 0x004E4942:
            binary = data[off + 8:off + 8 + n]
    return doc, binary


def accessor(doc, binary, index):
    a = doc["accessors"][index]
    view = doc["bufferViews"][a["bufferView"]]
    fmt, size, scale = _TYPES[a["componentType"]]
    n = _SIZES[a["type"]]
    stride = view.get("byteStride", size * n)
    base = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    out = []
    for i in range(a["count"]):
        v = struct.unpack_from("<" + fmt * n, binary, base + i * stride)
        if a.get("normalized"):
            v = tuple(max(x / scale, -1.0) for x in v)
        out.append(v)
    return out


def read_dae(path):
    """Colour sets {name: {position: set of colours}} in set order, the paint set, the morph names,
    the material names."""
    root = ET.parse(path).getroot()
    geometries = {g.get("id"): g for g in root.iter(NS + "geometry")}
    morph = next(root.iter(NS + "morph"), None)
    base_id = morph.get("source")[1:] if morph is not None else next(iter(geometries))
    targets = []
    if morph is not None:
        ids = next(morph.iter(NS + "IDREF_array")).text.split()
        targets = [geometries[i].get("name") for i in ids]
    mesh = geometries[base_id].find(NS + "mesh")
    sources = {s.get("id"): s for s in mesh.findall(NS + "source")}

    def values(sid):
        s = sources[sid]
        floats = [float(x) for x in s.find(NS + "float_array").text.split()]
        stride = int(s.find(".//" + NS + "accessor").get("stride"))
        return [tuple(floats[i:i + stride]) for i in range(0, len(floats), stride)]

    vertices = mesh.find(NS + "vertices")
    positions = values(vertices.find(NS + "input").get("source")[1:])
    colours = {}
    order = []
    for prim in list(mesh.findall(NS + "triangles")) + list(mesh.findall(NS + "polylist")):
        inputs = prim.findall(NS + "input")
        stride = max(int(i.get("offset")) for i in inputs) + 1
        p = [int(x) for x in prim.find(NS + "p").text.split()]
        vertex_offset = next(int(i.get("offset")) for i in inputs if i.get("semantic") == "VERTEX")
        for inp in inputs:
            if inp.get("semantic") != "COLOR":
                continue
            sid = inp.get("source")[1:]
            name = sources[sid].get("name")
            if name not in order:
                order.append(name)
            table = values(sid)
            off = int(inp.get("offset"))
            layer = colours.setdefault(name, {})
            for k in range(0, len(p), stride):
                pos = positions[p[k + vertex_offset]]
                layer.setdefault(pos, set()).add(table[p[k + off]][:3])
    paint = "paint" if "paint" in order else "Col" if "Col" in order else (order[0] if order else None)
    materials = sorted(m.get("name") for m in root.iter(NS + "material"))
    return {name: colours[name] for name in order}, paint, targets, materials


def key(p):
    return tuple(round(c, 4) for c in p)


def near(layer_by_position, p, tolerance=2e-4):
    """The colours at the positions within `tolerance` of p (the .dae rounds to 6 digits)."""
    out = set()
    for q, cs in layer_by_position.items():
        if max(abs(a - b) for a, b in zip(p, q)) <= tolerance:
            out |= cs
    return out


def mean_white(layer_by_position):
    white = [p for p, cs in layer_by_position.items() if any(luminance(c) >= 0.5 for c in cs)]
    if not white:
        return None
    return tuple(sum(p[i] for p in white) / len(white) for i in range(3))


def check(glb_path):
    dae_path = glb_path[:-4] + ".dae"
    problems = []
    doc, binary = read_glb(glb_path)
    dae_colours, paint, dae_targets, dae_materials = read_dae(dae_path)
    if len(doc.get("meshes", [])) != 1 or not doc["meshes"][0]["primitives"]:
        problems.append("expected one mesh")
    mesh = doc["meshes"][0]
    prims = mesh["primitives"]  # one per material
    attrs = prims[0]["attributes"]
    if any(set(p["attributes"]) != set(attrs) for p in prims):
        problems.append("primitives with different attributes")
    names = mesh.get("extras", {}).get("targetNames", [])
    if names != dae_targets:
        problems.append(f"targetNames {names} != .dae morph targets {dae_targets}")
    if any(set(t) != {"POSITION"} for p in prims for t in p.get("targets", [])):
        problems.append("morph targets hold more than POSITION")
    glb_materials = sorted({doc["materials"][p["material"]]["name"] for p in prims if "material" in p})
    if glb_materials != dae_materials:
        problems.append(f"materials {glb_materials} != .dae materials {dae_materials}")
    if doc.get("animations"):
        problems.append("has animations")
    anchors = [n for n in dae_colours if n != paint]
    want = sorted("_" + n.upper() for n in anchors)
    have = sorted(a for a in attrs if a.startswith("_"))
    if have != want:
        problems.append(f"custom attributes {have} != .dae anchor sets {want}")

    def attribute(name):
        return [v for p in prims for v in accessor(doc, binary, p["attributes"][name])]

    positions = attribute("POSITION")
    # glTF (x, y, z) is Blender (x, -z, y); the .dae holds Blender's coordinates.
    blender = [key((p[0], -p[2], p[1])) for p in positions]
    dae_by_key = {name: {} for name in dae_colours}
    for name, layer in dae_colours.items():
        for pos, cs in layer.items():
            dae_by_key[name].setdefault(key(pos), set()).update(cs)
    if "COLOR_0" not in attrs:
        problems.append("no COLOR_0")
    elif paint is not None:
        colour = attribute("COLOR_0")
        worst = 0.0
        for b, c in zip(blender, colour):
            options = dae_by_key[paint].get(b) or near(dae_by_key[paint], b)
            d = min((max(abs(linear_to_srgb(c[i]) - o[i]) for i in range(3)) for o in options), default=1.0)
            worst = max(worst, d)
        if worst > 1.0 / 255 + 1e-6:
            problems.append(f"COLOR_0 differs from the .dae paint by up to {worst:.4f} (sRGB)")
    for name in anchors:
        attr = "_" + name.upper()
        if attr not in attrs:
            continue
        values = attribute(attr)
        layer = {}
        for b, c in zip(blender, values):
            layer.setdefault(b, set()).add(tuple(linear_to_srgb(x) for x in c[:3]))
        a, d = mean_white(layer), mean_white(dae_by_key[name])
        if a is None or d is None or max(abs(x - y) for x, y in zip(a, d)) > 1e-4:
            problems.append(f"anchor {name}: glb {a} != dae {d}")
    size = os.path.getsize(glb_path)
    line = (f"{os.path.basename(glb_path)}: {len(positions)} vertices, {len(anchors)} anchors, "
            f"{len(names)} keys, {size} bytes")
    return line, problems


def main(args):
    paths = []
    for a in args or [os.path.dirname(os.path.abspath(__file__))]:
        if os.path.isdir(a):
            paths += sorted(os.path.join(a, f) for f in os.listdir(a) if f.endswith(".glb"))
        else:
            paths.append(a)
    failed = 0
    total = 0
    for p in paths:
        line, problems = check(p)
        total += os.path.getsize(p)
        print(line + ("" if not problems else "  FAILED"))
        for q in problems:
            print("  " + q)
        failed += bool(problems)
    print(f"{len(paths)} parts, {total} bytes, {failed} with differences")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
