"""Removes the data Blender's COLLADA exporter duplicates from the exported parts, losslessly for
the loader (engine/src/collada.cpp): every part loads to the same mesh, shape keys, paint layer and
anchors before and after.

Run after make_parts.py (scripts/make-parts.sh does); it only needs Python:
    python3 examples/parts/slim_parts.py examples/parts/*.dae

Blender writes every morph target as a complete mesh, with its own normals, every colour layer and
its own triangle list, although a shape key only contributes its positions. The colour layers are
written per triangle corner, although the parts colour whole vertices. Together that is about 85 %
of a file, and reading it is most of what checking a rule file that uses the parts costs. So:
- a morph target keeps its positions and <vertices> only;
- colour layers that give all corners of each vertex one colour (the anchor layers) move into the
  mesh's <vertices>, one colour per position; layers that colour corners differently (paint at
  hard colour edges) stay on the triangles and keep only their distinct colours. The layers keep
  their order, so the paint layer and the anchors are found as before.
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


def rewrite_colors(block, colors):
    """`block`, a colour <source> of stride 4, holding `colors` (lists of four number tokens)."""
    flat = " ".join(" ".join(c) for c in colors)
    block = re.sub(r'(<float_array\b[^>]*\bcount=")\d+("[^>]*>)[^<]*(</float_array>)',
                   lambda m: m.group(1) + str(4 * len(colors)) + m.group(2) + flat + m.group(3), block)
    return re.sub(r'(<accessor\b[^>]*\bcount=")\d+"', lambda m: m.group(1) + str(len(colors)) + '"', block)


def slim_colors(mesh):
    """Colour layers of a mesh with one <triangles>: those that colour whole vertices move into its
    <vertices>; those that stay per corner keep only their distinct colours."""
    primitives = list(PRIMITIVE.finditer(mesh))
    if len(primitives) != 1 or primitives[0].group(1) != "triangles":
        return mesh
    tri = primitives[0].group(0)
    inputs = [attrs(i) for i in INPUT.findall(tri)]
    colors = [i for i in inputs if i.get("semantic") == "COLOR"]
    vertex = [i for i in inputs if i.get("semantic") == "VERTEX"]
    if not colors or len(vertex) != 1 or len(re.findall(r'<p>', tri)) != 1:
        return mesh
    color_offset = colors[0].get("offset")
    if any(c.get("offset") != color_offset for c in colors) or any(
            i.get("offset") == color_offset for i in inputs if i.get("semantic") != "COLOR"):
        return mesh
    color_offset, vertex_offset = int(color_offset), int(vertex[0].get("offset", "0"))
    stride = max(int(i.get("offset", "0")) for i in inputs) + 1
    p = re.search(r'<p>([^<]*)</p>', tri).group(1).split()
    sources = dict((m.group(1), m.group(0)) for m in SOURCE.finditer(mesh))
    position_block = sources.get(position_source_id(mesh) or "")
    if len(p) % stride or position_block is None:
        return mesh
    position_count = len(float_tokens(position_block) or []) // 3
    corners = [(int(p[k + vertex_offset]), int(p[k + color_offset])) for k in range(0, len(p), stride)]
    if any(position >= position_count for position, _ in corners):
        return mesh
    layers = []  # (input, source block, colour per corner)
    for c in colors:
        block = sources.get(c.get("source", "").lstrip("#"))
        if block is None or not re.search(r'<accessor\b[^>]*\bstride="4"', block) or re.search(r'<accessor\b[^>]*\boffset=', block):
            return mesh
        values = float_tokens(block)
        per_corner = [values[4 * item:4 * item + 4] for _, item in corners]
        if any(len(color) != 4 for color in per_corner):
            return mesh
        layers.append((c, block, per_corner))

    def per_position(per_corner):
        colors = [None] * position_count
        for (position, _), color in zip(corners, per_corner):
            if colors[position] is None:
                colors[position] = color
            elif colors[position] != color:
                return None  # a vertex with two colours: the layer stays per corner
        return [c or ["0", "0", "0", "1"] for c in colors]

    # The loader lists a primitive's layers before those of <vertices>: only a tail of the layers
    # moves, so their order stays.
    first_moved = len(layers)
    while first_moved > 0 and per_position(layers[first_moved - 1][2]) is not None:
        first_moved -= 1
    staying, moving = layers[:first_moved], layers[first_moved:]
    for _, block, per_corner in moving:
        mesh = mesh.replace(block, rewrite_colors(block, per_position(per_corner)))
    if moving:
        vertices = re.search(r'<vertices\b.*?</vertices>', mesh, re.S).group(0)
        last_input = list(INPUT.finditer(vertices))[-1]
        indent = re.search(r'\n([ \t]*)<input', vertices).group(1)
        added = "".join(f'\n{indent}<input semantic="COLOR" source="{c["source"]}"/>' for c, _, _ in moving)
        mesh = mesh.replace(vertices, vertices[:last_input.end()] + added + vertices[last_input.end():])

    new_tri = tri
    for c, _, _ in moving:
        new_tri = re.sub(r'\n[ \t]*<input semantic="COLOR" source="' + re.escape(c["source"]) + '"[^>]*/>', "", new_tri)
    if staying:
        # The corners index the distinct colour combinations of the staying layers.
        combination_index, combinations, column = {}, [], []
        for k in range(len(corners)):
            combination = tuple(tuple(per_corner[k]) for _, _, per_corner in staying)
            if combination not in combination_index:
                combination_index[combination] = len(combinations)
                combinations.append(combination)
            column.append(str(combination_index[combination]))
        for n, (_, block, _) in enumerate(staying):
            mesh = mesh.replace(block, rewrite_colors(block, [list(c[n]) for c in combinations]))
        kept = [column[k // stride] if k % stride == color_offset else v for k, v in enumerate(p)]
    else:
        def shift_offset(m):
            offset = int(m.group(2))
            return m.group(1) + str(offset - 1 if offset > color_offset else offset) + '"'
        new_tri = re.sub(r'(<input\b[^>]*\boffset=")(\d+)"', shift_offset, new_tri)
        kept = [v for k, v in enumerate(p) if k % stride != color_offset]
    new_tri = re.sub(r'<p>[^<]*</p>', lambda m: "<p>" + " ".join(kept) + "</p>", new_tri)
    return mesh.replace(tri, new_tri)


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
