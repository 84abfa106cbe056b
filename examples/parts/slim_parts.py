"""Removes the data Blender's COLLADA exporter duplicates from the exported parts, losslessly for
the loader (engine/src/collada.cpp): every part loads to the same mesh, shape keys, paint layer and
anchors before and after.

Run after make_parts.py (scripts/make-parts.sh does); it only needs Python:
    python3 examples/parts/slim_parts.py examples/parts/*.dae

Blender writes every morph target as a complete mesh, with its own normals, every colour layer and
its own triangle list, although a shape key only contributes its positions. The colour layers are
written per triangle corner, repeating the same few colours. Together that is more than 80 % of a
file, and reading it is most of what checking a rule file that uses the parts costs. So:
- a morph target keeps its positions and <vertices> only;
- the colour layers, written with one colour per corner (4 476 corners of a body part, most of
  them black in every anchor layer), keep only the distinct combinations of colours that corners
  use (a few dozen); the corners index those. The layers keep their names and order, so the paint
  layer and the anchors are found as before.
A file whose layout differs from what Blender writes is left as it is. Running the script twice
changes nothing the second time.
"""
import re
import sys

SOURCE = re.compile(r'\n[ \t]*<source id="([^"]*)"[^>]*>.*?</source>', re.S)
PRIMITIVE = re.compile(r'\n[ \t]*<(triangles|polylist|polygons|trifans|tristrips|lines|linestrips)\b.*?</\1>', re.S)
INPUT = re.compile(r'<input\b([^>]*)/>')
ATTR = re.compile(r'(\w+)="([^"]*)"')


def attrs(text):
    return dict(ATTR.findall(text))


def morph_target_ids(text):
    ids = set()
    for morph in re.findall(r'<morph\b.*?</morph>', text, re.S):
        for names in re.findall(r'<IDREF_array[^>]*>([^<]*)</IDREF_array>', morph):
            ids.update(names.split())
    return ids


def position_source_id(mesh):
    vertices = re.search(r'<vertices\b.*?</vertices>', mesh, re.S)
    if not vertices:
        return None
    for inp in INPUT.findall(vertices.group(0)):
        a = attrs(inp)
        if a.get("semantic") == "POSITION":
            return a.get("source", "").lstrip("#")
    return None


def slim_morph_target(mesh):
    """Keeps the positions <source> and the <vertices> of a morph target's <mesh> body."""
    keep = position_source_id(mesh)
    if not keep or re.search(r'<vertices\b.*?</vertices>', mesh, re.S).group(0).count("<input") != 1:
        return mesh
    mesh = SOURCE.sub(lambda m: m.group(0) if m.group(1) == keep else "", mesh)
    return PRIMITIVE.sub("", mesh)


def float_tokens(source_block):
    array = re.search(r'<float_array\b[^>]*>([^<]*)</float_array>', source_block)
    return array.group(1).split() if array else None


def slim_colors(mesh):
    """The colour layers of a mesh made of <triangles> (one per material) keep only the distinct
    colour combinations its corners use: every layer lists them in the same order, and the
    corners of every <triangles> index them."""
    primitives = list(PRIMITIVE.finditer(mesh))
    if not primitives or any(m.group(1) != "triangles" for m in primitives):
        return mesh
    tris = []  # (primitive text, p tokens, stride, colour offset)
    colors = None
    for m in primitives:
        tri = m.group(0)
        inputs = [attrs(i) for i in INPUT.findall(tri)]
        these = [i for i in inputs if i.get("semantic") == "COLOR"]
        if not these or len(re.findall(r'<p>', tri)) != 1:
            return mesh
        if colors is None:
            colors = these
        elif these != colors:  # every primitive must index the same layers the same way
            return mesh
        color_offset = these[0].get("offset")
        if any(c.get("offset") != color_offset for c in these) or any(
                i.get("offset") == color_offset for i in inputs if i.get("semantic") != "COLOR"):
            return mesh
        stride = max(int(i.get("offset", "0")) for i in inputs) + 1
        p = re.search(r'<p>([^<]*)</p>', tri).group(1).split()
        if len(p) % stride:
            return mesh
        tris.append((tri, p, stride, int(color_offset)))
    items = [int(p[k + off]) for _, p, stride, off in tris for k in range(0, len(p), stride)]
    sources = dict((m.group(1), m.group(0)) for m in SOURCE.finditer(mesh))
    layers = []  # (source block, its colours)
    for c in colors:
        block = sources.get(c.get("source", "").lstrip("#"))
        if block is None or not re.search(r'<accessor\b[^>]*\bstride="4"', block) or re.search(r'<accessor\b[^>]*\boffset=', block):
            return mesh
        values = float_tokens(block)
        colours = [values[k:k + 4] for k in range(0, len(values), 4)]
        if any(item >= len(colours) or len(colours[item]) != 4 for item in items) or block in [b for b, _ in layers]:
            return mesh
        layers.append((block, colours))
    combination_index, combinations = {}, []
    columns = []
    for _, p, stride, off in tris:
        column = []
        for k in range(0, len(p), stride):
            item = int(p[k + off])
            combination = tuple(tuple(colours[item]) for _, colours in layers)
            if combination not in combination_index:
                combination_index[combination] = len(combinations)
                combinations.append(combination)
            column.append(str(combination_index[combination]))
        columns.append(column)
    for n, (block, _) in enumerate(layers):
        flat = " ".join(" ".join(c[n]) for c in combinations)
        new = re.sub(r'(<float_array\b[^>]*\bcount=")\d+("[^>]*>)[^<]*(</float_array>)',
                     lambda m: m.group(1) + str(4 * len(combinations)) + m.group(2) + flat + m.group(3), block)
        new = re.sub(r'(<accessor\b[^>]*\bcount=")\d+"', lambda m: m.group(1) + str(len(combinations)) + '"', new)
        mesh = mesh.replace(block, new)
    for (tri, p, stride, off), column in zip(tris, columns):
        kept = [column[k // stride] if k % stride == off else v for k, v in enumerate(p)]
        new_tri = re.sub(r'<p>[^<]*</p>', lambda m: "<p>" + " ".join(kept) + "</p>", tri)
        mesh = mesh.replace(tri, new_tri)
    return mesh


def slim(text):
    targets = morph_target_ids(text)

    def geometry(m):
        mesh = m.group(3)
        mesh = slim_morph_target(mesh) if m.group(2) in targets else slim_colors(mesh)
        return m.group(1) + mesh + m.group(4)
    return re.sub(r'(<geometry id="([^"]*)"[^>]*>\s*<mesh>)(.*?)(</mesh>)', geometry, text, flags=re.S)


def main(paths):
    for path in paths:
        with open(path, encoding="utf-8", newline="") as f:
            text = f.read()
        slimmed = slim(text)
        if slimmed != text:
            with open(path, "w", encoding="utf-8", newline="") as f:
                f.write(slimmed)
            print(f"{path}: {len(text)} -> {len(slimmed)} bytes")


if __name__ == "__main__":
    main(sys.argv[1:])
