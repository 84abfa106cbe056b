"""Builds the example part library procedurally and exports every part as COLLADA and glTF.

Run headless (scripts/make-parts.sh does this):
    blender -b --factory-startup -P examples/parts/make_parts.py -- <output folder> [--format dae|glb|both] [part...]

Each part is written as <name>.dae (Blender's COLLADA exporter) and <name>.glb (Blender's glTF
exporter, set up by mcl_part_export.py, beside this script), from the same object.

Conventions (see docs/examples.md):
- Geometry is authored in the generator's frame: +X left, +Y up, +Z front, metres. It is turned
  into Blender's Z-up frame (X, -Z, Y) just before export, so Blender's exporter writes Z_UP and
  the loader's conversion brings it back.
- Body sections of one platform are lofted from one cross-section function, so the ring where two
  sections meet is identical in both. Shape keys are functions of the vehicle-frame position that
  every neighbouring section shares (`wide`, `round`, `tall`) or that vanish at the shared ring
  (`long` moves each section's far end), so no gap opens where parts meet.
- Anchors are extra colour layers named after the attachment point: a tiny marker tetrahedron,
  hidden inside the body or hub, is white in its layer and everything else is black. The anchor
  (the mean of the white vertices) follows the shape keys because the markers are deformed with
  the rest of the mesh.
- The `paint` layer uses white for the primary colour and black for the secondary colour; glass,
  lights, tyres (0.05, not pure black) and chrome keep their colours.
- Materials follow the faces' colours (ROAD_MATERIALS, with a part's own `materials` on top): the
  name's first dot-separated word is the class the generator renders (paint, glass, chrome,
  rubber, light, plastic, metal; see docs/parts.md). Anchor markers stay paint.
"""
import math
import os
import sys

import bmesh
import bpy
from mathutils import Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mcl_part_export  # noqa: E402  (the glTF export settings of the MCL convention)
import make_ship_parts  # noqa: E402  (the spaceship's parts)

# ---------------------------------------------------------------- colours (paint layer)
PRIMARY = (1.0, 1.0, 1.0)
SECONDARY = (0.0, 0.0, 0.0)
GLASS = (0.10, 0.12, 0.15)
TYRE = (0.05, 0.05, 0.05)
RUBBER = (0.08, 0.08, 0.08)   # arch liners, trims
PLASTIC = (0.18, 0.18, 0.19)  # unpainted bumpers, grilles
CHROME = (0.78, 0.79, 0.80)
RIM = (0.62, 0.63, 0.65)
HEADLAMP = (0.95, 0.93, 0.78)
TAILLAMP = (0.80, 0.06, 0.05)
INDICATOR = (0.95, 0.55, 0.05)
MARKER = (0.05, 0.05, 0.05)
REVERSING = (0.92, 0.92, 0.90)
PLATE = (0.92, 0.92, 0.88)

# ---------------------------------------------------------------- materials (by colour)
# The material of a face follows its colour; a part's `materials` adds to or overrides these.
# Colours not listed (primary and secondary paint among them) are paint.
ROAD_MATERIALS = {
    SECONDARY: "paint.trim",
    GLASS: "glass.window",
    TYRE: "rubber.tyre",
    RUBBER: "rubber.liner",
    PLASTIC: "plastic.trim",
    CHROME: "chrome.trim",
    RIM: "chrome.rim",
    HEADLAMP: "light.head",
    TAILLAMP: "light.tail",
    INDICATOR: "light.indicator",
    REVERSING: "light.reversing",
    PLATE: "plastic.plate",
}


def clamp(v, lo=0.0, hi=1.0):
    return max(lo, min(hi, v))


def lerp(a, b, t):
    return a + (b - a) * t


def smooth(t):
    t = clamp(t)
    return t * t * (3 - 2 * t)


# ---------------------------------------------------------------- mesh under construction
class Part:
    """One part: faces with colours, anchors, shape-key functions, all in part-local coordinates.

    `offset` is where the part's origin sits in its platform's vehicle frame; shared shape-key
    functions are evaluated there so neighbouring parts deform identically.
    """

    def __init__(self, name, offset=(0.0, 0.0, 0.0)):
        self.name = name
        self.offset = Vector(offset)
        self.body = bmesh.new()
        self.extras = bmesh.new()   # details added after the wheel wells are cut
        self.bm = self.body
        for bm in (self.body, self.extras):
            bm.faces.layers.int.new("tag")  # before any face exists: adding layers later invalidates faces
        self.colors = {}       # face index -> rgb, assigned after booleans
        self.anchors = []      # (name, local position)
        self.keys = []         # (name, fn(vehicle-frame Vector) -> Vector)
        self.color_fn = None   # fn(centre, normal) -> rgb, local coordinates
        self.cutters = []      # bmesh of closed solids subtracted from the body
        self.materials = None  # colour -> material name, for parts that name their materials
        self.ground_markers = set()  # anchors whose markers lie flat (see anchor())

    # -- primitives --------------------------------------------------------
    def add_faces(self, verts, faces, color=None):
        vs = [self.bm.verts.new(v) for v in verts]
        out = []
        for f in faces:
            try:
                face = self.bm.faces.new([vs[i] for i in f])
            except ValueError:
                continue
            face[self.tag_layer()] = _color_tag(color)
            out.append(face)
        return out

    def details(self):
        """Everything added from now on is left out of the boolean cuts."""
        self.bm = self.extras

    def tag_layer(self):
        return self.bm.faces.layers.int["tag"]

    def loft(self, rings, color=None, cap_start=True, cap_end=True):
        """Quads between consecutive closed rings of equal size; fans close the ends."""
        n = len(rings[0])
        verts = [v for ring in rings for v in ring]
        faces = []
        for r in range(len(rings) - 1):
            for i in range(n):
                a, b = r * n + i, r * n + (i + 1) % n
                faces.append((a, b, b + n, a + n))
        base = len(verts)
        extra = []
        for want, r in ((cap_start, 0), (cap_end, len(rings) - 1)):
            if not want:
                continue
            c = sum((Vector(p) for p in rings[r]), Vector()) / n
            extra.append(tuple(c))
            ci = base + len(extra) - 1
            for i in range(n):
                faces.append((r * n + i, ci, r * n + (i + 1) % n))
        return self.add_faces(verts + extra, faces, color)

    def revolve(self, profile, segments=32, color=None, axis="x", center=(0, 0, 0), arc=(0.0, 2 * math.pi)):
        """Revolve (radius, axial) points about an axis. Full turns are closed; the profile
        should start and end on the axis (radius 0) or form a closed loop via close=True."""
        full = abs(arc[1] - arc[0] - 2 * math.pi) < 1e-6
        steps = segments if full else segments + 1
        rings = []
        for (r, a) in profile:
            ring = []
            for s in range(steps):
                t = arc[0] + (arc[1] - arc[0]) * s / segments
                cy, cz = r * math.cos(t), r * math.sin(t)
                if axis == "x":
                    ring.append((center[0] + a, center[1] + cy, center[2] + cz))
                elif axis == "z":
                    ring.append((center[0] + cy, center[1] + cz, center[2] + a))
                else:  # y axis
                    ring.append((center[0] + cy, center[1] + a, center[2] + cz))
            rings.append(ring)
        n = steps
        verts = [v for ring in rings for v in ring]
        faces = []
        for p in range(len(rings) - 1):
            for s in range(segments):
                a, b = p * n + s, p * n + (s + 1) % n
                faces.append((a, b, b + n, a + n))
        closed_profile = Vector(profile[0]) == Vector(profile[-1])
        if not full and closed_profile:  # close the ends of an open arc
            m = len(rings) - 1
            faces.append(tuple(p * n for p in range(m)))
            faces.append(tuple(p * n + segments for p in reversed(range(m))))
        return self.add_faces(verts, faces, color)

    def box(self, center, size, color=None, bevel=0.0, segments=2):
        """Axis-aligned box, optionally with bevelled edges (a separate closed piece)."""
        tmp = bmesh.new()
        bmesh.ops.create_cube(tmp, size=1.0)
        for v in tmp.verts:
            v.co = Vector((v.co.x * size[0] + center[0], v.co.y * size[1] + center[1], v.co.z * size[2] + center[2]))
        if bevel > 0:
            bmesh.ops.bevel(tmp, geom=list(tmp.edges), offset=min(bevel, min(size) * 0.45), segments=segments,
                            profile=0.5, affect='EDGES', clamp_overlap=True)
        self.merge(tmp, color)

    def merge(self, other, color=None):
        """Copy a bmesh into this part as a separate piece."""
        vmap = {}
        tag = self.tag_layer()
        for v in other.verts:
            vmap[v] = self.bm.verts.new(v.co)
        for f in other.faces:
            try:
                nf = self.bm.faces.new([vmap[v] for v in f.verts])
                nf[tag] = _color_tag(color)
            except ValueError:
                pass
        other.free()

    def anchor(self, name, pos, on_ground=False):
        """`on_ground`: the anchor is a contact point on the part's underside; its marker is a
        flat square facing down, so that nothing of it reaches below the point."""
        self.anchors.append((name, Vector(pos)))
        if on_ground:
            self.ground_markers.add(name)

    def key(self, name, fn):
        self.keys.append((name, fn))

    def cut_cylinder_x(self, center, radius, x_from, x_to, segments=40):
        """Register a solid cylinder along x to subtract (wheel wells)."""
        tmp = bmesh.new()
        bmesh.ops.create_cone(tmp, cap_ends=True, segments=segments, radius1=radius, radius2=radius,
                              depth=abs(x_to - x_from))
        for v in tmp.verts:  # created along z: turn onto the x axis
            x, y, z = v.co
            v.co = Vector((z + (x_from + x_to) / 2, y + center[1], x + center[2]))
        bmesh.ops.recalc_face_normals(tmp, faces=list(tmp.faces))  # the axis swap mirrored it
        self.cutters.append(tmp)


_COLOR_TAGS = []


def _color_tag(color):
    """Faces carry an int tag indexing a colour table, so colours survive booleans."""
    if color is None:
        return 0
    if color not in _COLOR_TAGS:
        _COLOR_TAGS.append(color)
    return _COLOR_TAGS.index(color) + 1


def _material_slot(materials, rgb, slots):
    """The mesh's material slot for a face of colour rgb (unlisted colours are paint)."""
    name = materials.get(tuple(rgb), "paint")
    if name not in slots:
        slots.append(name)
    return slots.index(name)


def _srgb_to_linear(c):
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def _make_material(name):
    """A node material with a white base colour, so the faces' colours come through unchanged.
    A lamp's material emits its lamp's colour (material colours are linear, the paint layer's
    are sRGB), so a vehicle's tail lamps glow red and its headlamps white."""
    mat = bpy.data.materials.get(name)
    if mat is None:
        mat = bpy.data.materials.new(name)
        mat.use_nodes = True
        mat.diffuse_color = (1.0, 1.0, 1.0, 1.0)
        bsdf = mat.node_tree.nodes.get("Principled BSDF")
        bsdf.inputs["Base Color"].default_value = (1.0, 1.0, 1.0, 1.0)
        glow = next((rgb for rgb, n in ROAD_MATERIALS.items() if n == name and name.startswith("light.")), None)
        if glow is not None:
            bsdf.inputs["Emission"].default_value = (*(_srgb_to_linear(c) for c in glow), 1.0)
    return mat


# ---------------------------------------------------------------- finishing and export
def to_blender(v):
    return Vector((v[0], -v[2], v[1]))


def finish_and_export(part, folder, report, formats=("dae", "glb")):
    bm = part.body
    bmesh.ops.remove_doubles(bm, verts=list(bm.verts), dist=1e-6)
    bmesh.ops.recalc_face_normals(bm, faces=list(bm.faces))
    mesh = bpy.data.meshes.new(part.name)
    bm.to_mesh(mesh)
    bm.free()
    obj = bpy.data.objects.new(part.name, mesh)
    bpy.context.scene.collection.objects.link(obj)

    # Wheel wells and other cut-outs: booleans, applied before any shape key exists. The FAST
    # solver is enough for these closed, simple solids, and unlike EXACT it gives the same
    # triangles on every run (with Blender on one thread, see scripts/make-parts.sh).
    cutter_objs = []
    for i, c in enumerate(part.cutters):
        cm = bpy.data.meshes.new(f"{part.name}_cut{i}")
        c.to_mesh(cm)
        c.free()
        co = bpy.data.objects.new(cm.name, cm)
        bpy.context.scene.collection.objects.link(co)
        mod = obj.modifiers.new(f"cut{i}", 'BOOLEAN')
        mod.operation = 'DIFFERENCE'
        mod.solver = 'FAST'
        mod.object = co
        cutter_objs.append(co)
    if cutter_objs:
        bpy.context.view_layer.update()
        dg = bpy.context.evaluated_depsgraph_get()
        cut = bpy.data.meshes.new_from_object(obj.evaluated_get(dg))
        obj.modifiers.clear()
        obj.data = cut
        for co in cutter_objs:
            bpy.data.objects.remove(co)
        mesh = cut

    bm = bmesh.new()
    bm.from_mesh(mesh)
    tag = bm.faces.layers.int.get("tag") or bm.faces.layers.int.new("tag")
    if len(part.extras.faces):
        bmesh.ops.recalc_face_normals(part.extras, faces=list(part.extras.faces))
        extra_tag = part.extras.faces.layers.int.get("tag")
        vmap = {v: bm.verts.new(v.co) for v in part.extras.verts}
        for f in part.extras.faces:
            try:
                nf = bm.faces.new([vmap[v] for v in f.verts])
                nf[tag] = f[extra_tag] if extra_tag is not None else 0
            except ValueError:
                pass
    part.extras.free()
    # Hard edges stay hard: split them so smooth shading does not smear across creases.
    bm.normal_update()
    sharp = [e for e in bm.edges if len(e.link_faces) == 2 and
             e.link_faces[0].normal.angle(e.link_faces[1].normal, 0.0) > math.radians(40)]
    bmesh.ops.split_edges(bm, edges=sharp)
    for f in bm.faces:
        f.smooth = True

    # Anchor markers: tetrahedra small enough to hide inside the body or hub.
    anchor_faces = []
    marker_faces = set()
    for name, pos in part.anchors:
        s = 0.006
        if name in part.ground_markers:
            corners, triangles = ((1, 0, 1), (1, 0, -1), (-1, 0, -1), (-1, 0, 1)), ((0, 2, 1), (0, 3, 2))
        else:
            corners = ((1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1))
            triangles = ((0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2))
        pts = [pos + Vector(d) * s for d in corners]
        vs = [bm.verts.new(p) for p in pts]
        fs = []
        for tri in triangles:
            f = bm.faces.new([vs[i] for i in tri])
            f[tag] = _color_tag(MARKER)
            fs.append(f)
        anchor_faces.append((name, set(vs)))
        marker_faces.update(fs)

    # Colours: explicit tags first, then the part's colour rule, else primary paint.
    bm.faces.ensure_lookup_table()
    material_slots = []
    paint = bm.loops.layers.color.new("paint")
    layers = [(name, bm.loops.layers.color.new(name), verts) for name, verts in anchor_faces]
    for f in bm.faces:
        t = f[tag]
        if t > 0:
            rgb = _COLOR_TAGS[t - 1]
        elif part.color_fn is not None:
            rgb = part.color_fn(f.calc_center_median(), f.normal)
        else:
            rgb = PRIMARY
        if part.materials is not None:
            f.material_index = _material_slot(part.materials, PRIMARY if f in marker_faces else rgb, material_slots)
        for loop in f.loops:
            loop[paint] = (*rgb, 1.0)
            for _, layer, verts in layers:
                loop[layer] = (1, 1, 1, 1) if loop.vert in verts else (0, 0, 0, 1)

    # Into Blender's frame, then shape keys as functions of the vehicle-frame position.
    bm.verts.index_update()
    marker_anchor = {}  # vertex index -> the anchor position its marker stands for
    for (name, verts), (_, pos) in zip(anchor_faces, part.anchors):
        for v in verts:
            marker_anchor[v.index] = pos
    local = [Vector(v.co) for v in bm.verts]
    for v in bm.verts:
        v.co = to_blender(v.co)
    bm.to_mesh(mesh)
    for name in material_slots:
        mesh.materials.append(_make_material(name))
    tris = sum(len(f.verts) - 2 for f in bm.faces)
    bm.free()
    obj.data = mesh
    moved_anchors = {}
    if part.keys:
        obj.shape_key_add(name="Basis")
        for name, fn in part.keys:
            sk = obj.shape_key_add(name=name, from_mix=False)
            for i, p in enumerate(local):
                anchor_pos = marker_anchor.get(i)
                if anchor_pos is None:
                    q = fn(p + part.offset) - part.offset
                else:
                    # Markers move rigidly with their anchor, so a key that leaves the anchor
                    # where it is does not touch the anchor's vertices at all.
                    shift = fn(anchor_pos + part.offset) - part.offset - anchor_pos
                    q = p + (shift if shift.length > 1e-6 else Vector())
                sk.data[i].co = to_blender(q)
            for aname, pos in part.anchors:
                d = (fn(pos + part.offset) - part.offset - pos).length
                if d > 1e-6:
                    moved_anchors.setdefault(aname, []).append(name)

    # The paint layer is the active and render colour layer (the glTF exporter writes the render
    # layer as COLOR_0; bmesh leaves the last layer created active).
    colors = obj.data.color_attributes
    colors.active_color_index = colors.render_color_index = colors.find("paint")
    for o in bpy.context.scene.objects:
        o.select_set(o == obj)
    bpy.context.view_layer.objects.active = obj
    if "dae" in formats:
        path = os.path.join(folder, part.name + ".dae")
        bpy.ops.wm.collada_export(filepath=path, selected=True, include_shapekeys=True,
                                  apply_modifiers=False, triangulate=True, limit_precision=True)
    if "glb" in formats:
        # (mcl_part_export leaves the face tags out: they only served to colour the faces.)
        _, warnings = mcl_part_export.export_part([obj], os.path.join(folder, part.name + ".glb"), verbose=False)
        for w in warnings:
            print(f"make_parts: {part.name}.glb: {w}")
    report.append((part.name, tris, [k for k, _ in part.keys], [a for a, _ in part.anchors], moved_anchors))
    bpy.data.objects.remove(obj)


# ---------------------------------------------------------------- body platforms
class Platform:
    """Shared dimensions and shape keys of one family of body sections (vehicle frame)."""

    def __init__(self, name, half_width, belt, roof, hub_y, tall_by):
        self.name = name
        self.w = half_width
        self.belt = belt        # reference belt height of the shared keys
        self.roof = roof
        self.hub_y = hub_y      # wheel centre height = tyre radius
        self.tall_by = tall_by

    # The keys every section of the platform shares, so rings where sections meet stay equal.
    def wide(self, p):
        return Vector((p.x * 1.10, p.y, p.z))

    def round(self, p):
        s = clamp((p.y - self.belt) / (self.roof - self.belt))
        return Vector((p.x * (1 - 0.11 * s * s), p.y, p.z))

    def tall(self, p, by=None):
        s = clamp((p.y - self.belt - 0.04) / (self.roof - self.belt - 0.04))
        return Vector((p.x, p.y + (by if by is not None else self.tall_by) * s, p.z))


def section(w, y0, yb, yt, tumble=0.20):
    """Half cross-section (x >= 0) from the bottom centre to the top centre: a rounded lower
    body up to the shoulder line, then either a greenhouse (glass sides, roof) or a crowned hood
    or deck when the top is close to the shoulder. Always 15 points so sections loft together."""
    h = max(yb - y0, 0.02)
    b = min(0.06, 0.22 * h)
    xb = w - 1.5 * b
    lower = [(0.0, y0), (0.55 * w, y0), (w - 2.2 * b, y0 + 0.08 * b), (w - 0.6 * b, y0 + 0.55 * b),
             (w, y0 + 1.6 * b), (w, y0 + 0.5 * h), (w - 0.1 * b, yb - 1.6 * b), (w - 0.5 * b, yb - 0.5 * b),
             (xb, yb)]
    gh = max(yt - yb, 0.0)
    g = smooth(gh / 0.22)
    gt = xb * (1 - tumble * g) - 0.02 * g
    glass = [(xb - 0.02, yb + 0.012), (lerp(xb - 0.02, gt, 0.55), yb + 0.5 * gh), (gt, yt - 0.05),
             (gt - 0.045, yt - 0.01), (0.5 * gt, yt), (0.0, yt)]
    crown = max(gh, 0.015)
    hood = [(0.93 * xb, yb + 0.30 * crown), (0.8 * xb, yb + 0.58 * crown), (0.64 * xb, yb + 0.8 * crown),
            (0.45 * xb, yb + 0.92 * crown), (0.22 * xb, yb + 0.985 * crown), (0.0, yb + crown)]
    upper = [(lerp(a[0], c[0], g), lerp(a[1], c[1], g)) for a, c in zip(hood, glass)]
    return lower + upper


def ring(shape, z, offset):
    """A closed ring at station z for shape (w, y0, yb, yt[, tumblehome]), in part coordinates."""
    half = section(*shape)
    full = half + [(-x, y) for (x, y) in reversed(half[1:-1])]
    return [(x - offset.x, y - offset.y, z - offset.z) for (x, y) in full]


def stations(z_from, z_to, step, dense_end=False, extra=()):
    """Loft stations from z_from to z_to; `dense_end` adds close stations before z_to, where a
    nose or tail rounds off quickly."""
    n = max(2, int(abs(z_to - z_from) / step) + 1)
    zs = [lerp(z_from, z_to, i / (n - 1)) for i in range(n)]
    if dense_end:
        toward = 1 if z_to > z_from else -1
        zs += [z_to - toward * d for d in (0.006, 0.02, 0.045, 0.08, 0.12)]
    lo, hi = min(z_from, z_to), max(z_from, z_to)
    zs += [z for z in extra if lo < z < hi]
    return sorted(set(round(z, 5) for z in zs), reverse=z_from > z_to)


def body_section(part, outline, z_from, z_to, step=0.09, dense_end=False, extra=()):
    """Loft one body section between two stations of an outline z -> (w, y0, yb, yt); `extra`
    stations put ring edges exactly on window pillars."""
    rings = [ring(outline(z), z, part.offset) for z in stations(z_from, z_to, step, dense_end, extra)]
    return part.loft(rings)


def nose(z, z_end, length):
    """0 away from the end of the vehicle, rising to 1 at the very end (round nose and tail)."""
    t = clamp(1 - abs(z_end - z) / length)
    return 1 - math.sqrt(max(0.0, 1 - t * t))


def wells(part, plat, axle_z, radius, inner_x):
    for side in (1, -1):
        x0, x1 = side * inner_x, side * (plat.w * 1.4)
        part.cut_cylinder_x((0, plat.hub_y - part.offset.y, axle_z - part.offset.z), radius,
                            min(x0, x1) - part.offset.x, max(x0, x1) - part.offset.x)


def body_colors(plat, part, outline, side_glass=None, end_glass=(), arches=(), glass_half_width=0.76):
    """Colour rule of a body section: glass in the greenhouse (side windows where side_glass(z),
    windscreen and rear window over the z ranges in end_glass), window frames and sills in the
    secondary colour, wheel-well liners dark, the rest primary paint."""
    off = part.offset

    def rule(c, n):
        p = c + off
        for axle_z, radius in arches:
            if abs(p.x) < plat.w - 0.004 and math.hypot(p.y - plat.hub_y, p.z - axle_z) < radius + 0.004:
                return RUBBER
        w, y0, yb, yt = outline(p.z)[:4]
        if yt - yb > 0.15 and p.y > yb + 0.03:
            if abs(n.x) > 0.45:
                if side_glass and side_glass(p.z) and p.y < yt - 0.045:
                    return GLASS
                return SECONDARY
            if any(a <= p.z <= b for a, b in end_glass) and abs(p.x) < glass_half_width * w \
                    and p.y < plat.roof - 0.045:
                return GLASS
            if p.y > yt - 0.03:
                return PRIMARY
            return SECONDARY
        if p.y < y0 + 0.07:
            return SECONDARY
        return PRIMARY
    return rule


def follow(host_fn, anchor_vehicle):
    """A key for an attached part that bends it the way `host_fn` bends the host around the
    anchor, without moving it along (the anchor already carries it)."""
    shift = host_fn(Vector(anchor_vehicle)) - Vector(anchor_vehicle)
    return lambda p: host_fn(p) - shift


def ramp_z(start, end, by):
    """z displacement growing smoothly from 0 at `start` to `by` at `end` and beyond."""
    return lambda p: Vector((p.x, p.y, p.z + by * smooth((p.z - start) / (end - start))))


def compose(*fns):
    def f(p):
        for fn in fns:
            p = fn(p)
        return p
    return f


# ---------------------------------------------------------------- car platform (hatchback, sedan)
TYRE_R = 0.31
WELL_R = 0.36
CAR = dict(nose=2.02, axle_f=1.30, joint_f=0.78, ws_top=0.05, joint_r=-0.78, axle_r=-1.20,
           tail={"hatch": -1.74, "sedan": -2.12}, roof=1.44, w=0.86, hub_x=0.74)


def car_outline(rear):
    c = CAR
    tail = c["tail"][rear]

    def outline(z):
        w = c["w"] * (1 - 0.09 * nose(z, c["nose"], 0.40) - 0.07 * nose(z, tail, 0.30))
        y0 = 0.17 + 0.12 * smooth((z - 1.62) / 0.40) + 0.13 * smooth(((tail + 0.45) - z) / 0.45)
        yb = 0.90 - 0.11 * smooth((z - c["joint_f"]) / (c["nose"] - c["joint_f"])) \
            - 0.10 * nose(z, c["nose"], 0.22) - 0.06 * nose(z, tail, 0.16)
        if z >= c["joint_f"]:
            yt = yb + 0.03
        elif z >= c["ws_top"]:
            t = (c["joint_f"] - z) / (c["joint_f"] - c["ws_top"])
            yt = 0.93 + (c["roof"] - 0.93) * (1 - (1 - t) ** 1.7)
        elif z >= c["joint_r"]:
            yt = c["roof"] - 0.02 * ((c["ws_top"] - z) / (c["ws_top"] - c["joint_r"])) ** 2
        elif rear == "hatch":
            if z >= -1.24:
                yt = 1.42 - 0.03 * ((c["joint_r"] - z) / 0.46) ** 2
            else:
                t = (-1.24 - z) / (-1.24 - tail)
                yt = lerp(1.39, yb + 0.05, t ** 1.25)
        else:
            if z >= -1.42:
                t = (c["joint_r"] - z) / 0.64
                yt = 1.42 - (1.42 - (yb + 0.07)) * t ** 1.35
            else:
                yt = yb + 0.07 + 0.015 * smooth((-1.42 - z) / 0.6)
        return w, y0, yb, max(yt, yb + 0.012)
    return outline


CAR_PLAT = Platform("car", CAR["w"], 0.90, CAR["roof"], TYRE_R, 0.12)


def car_front():
    c, plat = CAR, CAR_PLAT
    outline = car_outline("hatch")
    p = Part("car_front", offset=(0, 0.25, c["joint_f"]))
    body_section(p, outline, c["joint_f"], c["nose"], dense_end=True)
    wells(p, plat, c["axle_f"], WELL_R, 0.58)
    p.details()
    # Grille and its chrome bar between the headlights.
    w, y0, yb, yt = outline(c["nose"] - 0.03)[:4]
    off = p.offset
    p.box((0, 0.52 - off.y, c["nose"] - 0.012 - off.z), (0.62, 0.12, 0.05), PLASTIC, bevel=0.015)
    p.box((0, 0.60 - off.y, c["nose"] - 0.008 - off.z), (0.56, 0.018, 0.05), CHROME, bevel=0.006)
    p.color_fn = body_colors(plat, p, outline, arches=[(c["axle_f"], WELL_R)])
    add_car_front_anchors(p, outline, c["nose"], c["axle_f"], plat)
    nose_round = lambda q: Vector((q.x * (1 - 0.07 * smooth((q.z - c["axle_f"]) / (c["nose"] - c["axle_f"])) ** 2), q.y, q.z))
    p.key("wide", plat.wide)
    p.key("round", compose(plat.round, nose_round))
    p.key("long", ramp_z(c["axle_f"] + 0.30, c["nose"], 0.22))
    return p


def add_car_front_anchors(p, outline, z_nose, axle_z, plat, hub_x=None, lamp_y=None, scoop_z=None):
    off = p.offset
    hub_x = hub_x or CAR["hub_x"]
    p.anchor("wheel_left", Vector((hub_x, plat.hub_y, axle_z)) - off)
    p.anchor("wheel_right", Vector((-hub_x, plat.hub_y, axle_z)) - off)
    zl = z_nose - 0.04
    w, y0, yb, yt = outline(zl)[:4]
    ly = lamp_y if lamp_y is not None else yb - 0.07
    p.anchor("light_left", Vector((0.66 * w, ly, zl)) - off)
    p.anchor("light_right", Vector((-0.66 * w, ly, zl)) - off)
    p.anchor("bumper", Vector((0, y0 + 0.10, z_nose - 0.05)) - off)
    zs = scoop_z if scoop_z is not None else axle_z + 0.05
    w, y0, yb, yt = outline(zs)[:4]
    p.anchor("hood_center", Vector((0, yt - 0.012, zs)) - off)


def car_cabin(doors):
    c, plat = CAR, CAR_PLAT
    outline = car_outline("hatch")
    p = Part(f"car_cabin_{doors}door")
    pillars = [(-0.07, 0.01)] if doors == 4 else [(-0.40, -0.32)]
    body_section(p, outline, c["joint_r"], c["joint_f"], step=0.08, extra=[z for pl in pillars for z in pl])
    side = lambda z: c["joint_r"] + 0.02 < z < c["joint_f"] - 0.02 and not any(a <= z <= b for a, b in pillars)
    p.color_fn = body_colors(plat, p, outline, side_glass=side, end_glass=[(c["ws_top"] + 0.04, c["joint_f"])])
    p.anchor("front", (0, 0.25, c["joint_f"]))
    p.anchor("rear", (0, 0.25, c["joint_r"]))
    for side_sign, sname in ((1, "left"), (-1, "right")):
        p.anchor(f"mirror_{sname}", (side_sign * (c["w"] - 0.03), 0.87, c["joint_f"] - 0.10))
        p.anchor(f"handle_front_{sname}", (side_sign * (c["w"] - 0.008), 0.80, 0.14 if doors == 4 else -0.22))
        if doors == 4:
            p.anchor(f"handle_rear_{sname}", (side_sign * (c["w"] - 0.008), 0.80, -0.62))
    p.anchor("roof", (0, c["roof"] - 0.015, -0.30))
    p.key("wide", plat.wide)
    p.key("round", plat.round)
    p.key("tall", plat.tall)
    # A longer cabin stretches the rear doors; the front door, mirrors and windscreen stay.
    p.key("long", ramp_z(-0.10, -0.55, -0.30) if doors == 4 else ramp_z(-0.45, -0.70, -0.30))
    return p


def car_rear(style):
    c, plat = CAR, CAR_PLAT
    outline = car_outline(style)
    tail = c["tail"][style]
    p = Part(f"car_rear_{style}", offset=(0, 0.25, c["joint_r"]))
    body_section(p, outline, c["joint_r"], tail, dense_end=True)
    wells(p, plat, c["axle_r"], WELL_R, 0.58)
    if style == "hatch":
        side = lambda z: -1.16 < z < c["joint_r"] - 0.10
        ends = [(tail + 0.16, -1.28)]
    else:
        side = lambda z: -1.12 < z < c["joint_r"] - 0.10
        ends = [(-1.40, c["joint_r"] - 0.04)]
    p.color_fn = body_colors(plat, p, outline, side_glass=side, end_glass=ends, arches=[(c["axle_r"], WELL_R)])
    add_rear_anchors(p, outline, tail, c["axle_r"], plat, spoiler_z=(-1.27 if style == "hatch" else tail + 0.10))
    tail_round = lambda q: Vector((q.x * (1 - 0.05 * smooth((c["axle_r"] - q.z) / (c["axle_r"] - tail)) ** 2), q.y, q.z))
    p.key("wide", plat.wide)
    p.key("round", compose(plat.round, tail_round))
    if style == "hatch":
        p.key("tall", plat.tall)
    p.key("long", ramp_z(c["axle_r"] - 0.30, tail, -0.25))
    return p


def add_rear_anchors(p, outline, tail, axle_z, plat, spoiler_z, hub_x=None, lamp_y=None, lamp_x=0.70):
    off = p.offset
    hub_x = hub_x or CAR["hub_x"]
    p.anchor("wheel_left", Vector((hub_x, plat.hub_y, axle_z)) - off)
    p.anchor("wheel_right", Vector((-hub_x, plat.hub_y, axle_z)) - off)
    zl = tail + 0.04
    w, y0, yb, yt = outline(zl)[:4]
    ly = lamp_y if lamp_y is not None else yb - 0.08
    p.anchor("light_left", Vector((lamp_x * w, ly, zl)) - off)
    p.anchor("light_right", Vector((-lamp_x * w, ly, zl)) - off)
    p.anchor("bumper", Vector((0, y0 + 0.10, tail + 0.05)) - off)
    w, y0, yb, yt = outline(spoiler_z)[:4]
    p.anchor("spoiler", Vector((0, yt - 0.012, spoiler_z)) - off)
    p.anchor("exhaust", Vector((0.40 * w, y0 - 0.03, tail + 0.12)) - off)
    p.anchor("hitch", Vector((0, y0 + 0.04, tail + 0.06)) - off)


# ---------------------------------------------------------------- sports platform
SPORTS = dict(nose=2.12, axle_f=1.40, joint_f=0.72, ws_top=-0.12, joint_r=-0.70, axle_r=-1.28,
              tail=-1.98, roof=1.20, w=0.93, hub_x=0.79)
SPORTS_WELL_R = 0.35


def sports_outline(z):
    c = SPORTS
    w = c["w"] * (1 - 0.10 * nose(z, c["nose"], 0.45) - 0.05 * nose(z, c["tail"], 0.25)) \
        + 0.035 * math.exp(-((z - c["axle_r"]) / 0.35) ** 2)  # hips over the rear wheels
    y0 = 0.12 + 0.06 * smooth((z - 1.8) / 0.32) + 0.10 * smooth(((c["tail"] + 0.35) - z) / 0.35)
    yb = 0.76 - 0.20 * smooth((z - c["joint_f"]) / (c["nose"] - c["joint_f"])) ** 0.8 \
        - 0.07 * nose(z, c["nose"], 0.20) - 0.05 * nose(z, c["tail"], 0.15) \
        + 0.07 * math.exp(-((z - c["axle_f"]) / 0.32) ** 2)  # wings bulge over the front wheels
    if z >= c["joint_f"]:
        yt = yb + 0.025
    elif z >= c["ws_top"]:
        t = (c["joint_f"] - z) / (c["joint_f"] - c["ws_top"])
        yt = yb + 0.025 + (c["roof"] - yb - 0.025) * (1 - (1 - t) ** 1.9)
    elif z >= c["joint_r"]:
        yt = c["roof"] - 0.03 * ((c["ws_top"] - z) / (c["ws_top"] - c["joint_r"])) ** 2
    else:  # fastback: one long rear window down to a short deck
        t = clamp((c["joint_r"] - z) / (c["joint_r"] - (c["tail"] + 0.35)))
        yt = lerp(c["roof"] - 0.03, yb + 0.04, t ** 1.15)
    return w, y0, yb, max(yt, yb + 0.012)


SPORTS_PLAT = Platform("sports", SPORTS["w"], 0.76, SPORTS["roof"], TYRE_R, 0.08)


def sports_front():
    c, plat = SPORTS, SPORTS_PLAT
    p = Part("sports_front", offset=(0, 0.22, c["joint_f"]))
    body_section(p, sports_outline, c["joint_f"], c["nose"], dense_end=True)
    wells(p, plat, c["axle_f"], SPORTS_WELL_R, 0.62)
    p.details()
    off = p.offset
    # Splitter and a wide low intake instead of a separate bumper.
    p.box((0, 0.14 - off.y, c["nose"] - 0.06 - off.z), (1.50, 0.025, 0.16), PLASTIC, bevel=0.008)
    p.box((0, 0.27 - off.y, c["nose"] - 0.015 - off.z), (0.90, 0.10, 0.05), PLASTIC, bevel=0.02)
    p.color_fn = body_colors(plat, p, sports_outline, arches=[(c["axle_f"], SPORTS_WELL_R)])
    add_car_front_anchors(p, sports_outline, c["nose"], c["axle_f"], plat, hub_x=c["hub_x"],
                          scoop_z=c["axle_f"] - 0.30)
    p.anchors = [a for a in p.anchors if a[0] != "bumper"]
    nose_round = lambda q: Vector((q.x * (1 - 0.08 * smooth((q.z - c["axle_f"]) / (c["nose"] - c["axle_f"])) ** 2), q.y, q.z))
    p.key("wide", plat.wide)
    p.key("round", compose(plat.round, nose_round))
    p.key("long", ramp_z(c["axle_f"] + 0.28, c["nose"], 0.20))
    return p


def sports_cabin():
    c, plat = SPORTS, SPORTS_PLAT
    p = Part("sports_cabin")
    body_section(p, sports_outline, c["joint_r"], c["joint_f"], step=0.08)
    side = lambda z: -0.62 < z < c["joint_f"] - 0.06
    p.color_fn = body_colors(plat, p, sports_outline, side_glass=side,
                             end_glass=[(c["ws_top"] + 0.04, c["joint_f"])])
    p.anchor("front", (0, 0.22, c["joint_f"]))
    p.anchor("rear", (0, 0.22, c["joint_r"]))
    for sgn, sname in ((1, "left"), (-1, "right")):
        p.anchor(f"mirror_{sname}", (sgn * (c["w"] - 0.03), 0.73, c["joint_f"] - 0.12))
        p.anchor(f"handle_front_{sname}", (sgn * (c["w"] - 0.008), 0.66, -0.45))
    p.key("wide", plat.wide)
    p.key("round", plat.round)
    p.key("tall", plat.tall)
    return p


def sports_rear():
    c, plat = SPORTS, SPORTS_PLAT
    p = Part("sports_rear", offset=(0, 0.22, c["joint_r"]))
    body_section(p, sports_outline, c["joint_r"], c["tail"], dense_end=True)
    wells(p, plat, c["axle_r"], SPORTS_WELL_R, 0.62)
    p.details()
    off = p.offset
    p.box((0, 0.20 - off.y, c["tail"] + 0.06 - off.z), (1.30, 0.10, 0.10), PLASTIC, bevel=0.02)  # diffuser
    for sgn in (1, -1):  # side intakes ahead of the rear wheels
        p.box((sgn * (c["w"] - 0.005), 0.52 - off.y, -0.86 - off.z), (0.03, 0.12, 0.26), PLASTIC, bevel=0.01)
    p.color_fn = body_colors(plat, p, sports_outline, end_glass=[(c["tail"] + 0.40, c["joint_r"] - 0.02)],
                             arches=[(c["axle_r"], SPORTS_WELL_R)])
    add_rear_anchors(p, sports_outline, c["tail"], c["axle_r"], plat, spoiler_z=c["tail"] + 0.12,
                     hub_x=c["hub_x"], lamp_x=0.62)
    p.anchors = [a for a in p.anchors if a[0] not in ("bumper", "hitch")]
    p.key("wide", plat.wide)
    p.key("round", plat.round)
    p.key("long", ramp_z(c["axle_r"] - 0.30, c["tail"], -0.22))
    return p


# ---------------------------------------------------------------- truck platform (pickup, van, bus)
OFFROAD_R = 0.40
TRUCK_WELL_R = 0.46
TRUCK = dict(nose=2.50, axle_f=1.70, joint_f=1.05, roof=1.92, w=0.96, hub_x=0.80,
             cab_ws_top=0.50, cab_joint_r=-0.72, bed_tail=-2.62, bed_axle=-1.78,
             van_ws_top=0.55, van_axle=-1.75, van_tail=-2.72)


def truck_outline(kind):
    c = TRUCK

    def outline(z):
        tail = c["van_tail"] if kind == "van" else c["bed_tail"]
        w = c["w"] * (1 - 0.06 * nose(z, c["nose"], 0.30) - 0.04 * nose(z, tail, 0.20))
        y0 = 0.44 + 0.06 * smooth((z - 2.25) / 0.25)
        yb = 1.22 - 0.08 * smooth((z - c["joint_f"]) / (c["nose"] - c["joint_f"])) \
            - 0.10 * nose(z, c["nose"], 0.14) - 0.04 * nose(z, tail, 0.12)
        if kind == "bed":
            return w, y0, yb, yb + 0.02, 0.08
        if z >= c["joint_f"]:
            return w, y0, yb, yb + 0.035, 0.08
        ws_top = c["cab_ws_top"] if kind == "pickup" else c["van_ws_top"]
        if z >= ws_top:
            t = (c["joint_f"] - z) / (c["joint_f"] - ws_top)
            yt = yb + 0.035 + (c["roof"] - yb - 0.035) * (1 - (1 - t) ** 1.5)
        elif kind in ("pickup", "bed"):
            if z >= c["cab_joint_r"] and kind == "pickup":
                yt = c["roof"] - 0.015 * ((ws_top - z) / (ws_top - c["cab_joint_r"])) ** 2
            else:
                yt = yb + 0.02  # bed rails
        else:
            yt = c["roof"] - 0.03 * smooth((c["van_axle"] - z) / (c["van_axle"] - tail)) \
                - 0.10 * nose(z, tail, 0.12)
        return w, y0, yb, max(yt, yb + 0.012), 0.08
    return outline


TRUCK_PLAT = Platform("truck", TRUCK["w"], 1.22, TRUCK["roof"], OFFROAD_R, 0.14)


def truck_front():
    c, plat = TRUCK, TRUCK_PLAT
    outline = truck_outline("pickup")
    p = Part("truck_front", offset=(0, 0.55, c["joint_f"]))
    body_section(p, outline, c["joint_f"], c["nose"], dense_end=True)
    wells(p, plat, c["axle_f"], TRUCK_WELL_R, 0.56)
    p.details()
    off = p.offset
    # A tall grille with bars between the lamps.
    p.box((0, 0.92 - off.y, c["nose"] - 0.012 - off.z), (1.05, 0.30, 0.05), PLASTIC, bevel=0.02)
    for i in range(4):
        p.box((0, 0.82 + i * 0.07 - off.y, c["nose"] + 0.006 - off.z), (0.98, 0.018, 0.03), CHROME, bevel=0.006)
    p.color_fn = body_colors(plat, p, outline, arches=[(c["axle_f"], TRUCK_WELL_R)])
    add_car_front_anchors(p, outline, c["nose"], c["axle_f"], plat, hub_x=c["hub_x"], lamp_y=0.98)
    p.key("wide", plat.wide)
    p.key("long", ramp_z(c["axle_f"] + 0.36, c["nose"], 0.18))
    return p


def pickup_cab():
    c, plat = TRUCK, TRUCK_PLAT
    outline = truck_outline("pickup")
    p = Part("pickup_cab")
    body_section(p, outline, c["cab_joint_r"], c["joint_f"], step=0.09)
    p.details()
    # The cab's back wall with its window (the loft's end cap is hidden by this panel).
    p.box((0, 1.58, c["cab_joint_r"] - 0.006), (1.20, 0.34, 0.012), GLASS, bevel=0.004)
    side = lambda z: c["cab_joint_r"] + 0.08 < z < c["joint_f"] - 0.04 and not (-0.12 < z < -0.04)
    p.color_fn = body_colors(plat, p, outline, side_glass=side, end_glass=[(c["cab_ws_top"] + 0.05, c["joint_f"])])
    p.anchor("front", (0, 0.55, c["joint_f"]))
    p.anchor("rear", (0, 0.55, c["cab_joint_r"]))
    for sgn, sname in ((1, "left"), (-1, "right")):
        p.anchor(f"mirror_{sname}", (sgn * (c["w"] - 0.03), 1.20, c["joint_f"] - 0.12))
        p.anchor(f"handle_front_{sname}", (sgn * (c["w"] - 0.008), 1.12, 0.0))
    p.anchor("roof", (0, c["roof"] - 0.015, 0.0))
    p.key("wide", plat.wide)
    p.key("round", plat.round)
    p.key("tall", plat.tall)
    # Crew cab: a second row of doors behind the first; the rear wall moves back.
    p.key("long", ramp_z(-0.10, -0.60, -0.55))
    return p


def pickup_bed():
    c, plat = TRUCK, TRUCK_PLAT
    outline = truck_outline("bed")
    p = Part("pickup_bed", offset=(0, 0.55, c["cab_joint_r"]))
    body_section(p, outline, c["cab_joint_r"], c["bed_tail"], dense_end=True)
    wells(p, plat, c["bed_axle"], TRUCK_WELL_R, 0.56)
    off = p.offset
    # The cargo box: an open tub cut from the top.
    tub = bmesh.new()
    bmesh.ops.create_cube(tub, size=1.0)
    lo, hi = (-c["w"] + 0.07, 0.80, c["bed_tail"] + 0.07), (c["w"] - 0.07, 1.60, c["cab_joint_r"] - 0.06)
    for v in tub.verts:
        v.co = Vector(tuple((lo[i] + hi[i]) / 2 - off[i] + v.co[i] * (hi[i] - lo[i]) for i in range(3)))
    p.cutters.append(tub)
    p.details()
    p.box((0, 0.84 - off.y, lerp(lo[2], hi[2], 0.5) - off.z), (2 * c["w"] - 0.16, 0.012, hi[2] - lo[2] - 0.02),
          PLASTIC)  # bed liner floor
    p.color_fn = body_colors(plat, p, outline, arches=[(c["bed_axle"], TRUCK_WELL_R)])
    inner = p.color_fn

    def rule(cn, n):
        q = cn + off
        if abs(q.x) < c["w"] - 0.065 and q.y > 0.79 and lo[2] - 0.005 < q.z < hi[2] + 0.005 and q.y < 1.23:
            return PLASTIC  # inside of the tub
        return inner(cn, n)
    p.color_fn = rule
    add_rear_anchors(p, outline, c["bed_tail"], c["bed_axle"], plat, spoiler_z=c["bed_tail"] + 0.05,
                     hub_x=c["hub_x"], lamp_y=1.02, lamp_x=0.93)
    p.anchors = [a for a in p.anchors if a[0] != "spoiler"]
    p.anchor("cargo", Vector((0, 0.86, (lo[2] + hi[2]) / 2)) - off)  # middle of the bed floor
    p.key("wide", plat.wide)
    p.key("long", ramp_z(c["bed_axle"] - 0.40, c["bed_tail"], -0.40))
    return p


def van_body(kind):
    c, plat = TRUCK, TRUCK_PLAT
    outline = truck_outline("van")
    p = Part(f"{kind}_body")
    bays = [(-2.55 + 0.78 * i, -2.55 + 0.78 * i + 0.68) for i in range(4)] + [(0.5 - 0.62, 0.98)]
    edges = [z for bay in bays for z in bay] + [0.12]
    body_section(p, outline, c["van_tail"], c["joint_f"], step=0.13, extra=edges)
    wells(p, plat, c["van_axle"], TRUCK_WELL_R, 0.56)
    if kind == "van":
        side = lambda z: 0.12 < z < c["joint_f"] - 0.04
        ends = [(c["van_ws_top"] + 0.05, c["joint_f"])]
    else:
        side = lambda z: any(a < z < b for a, b in bays)
        ends = [(c["van_ws_top"] + 0.05, c["joint_f"]), (c["van_tail"] - 0.01, c["van_tail"] + 0.04)]
    p.color_fn = body_colors(plat, p, outline, side_glass=side, end_glass=ends,
                             arches=[(c["van_axle"], TRUCK_WELL_R)])
    p.anchor("front", (0, 0.55, c["joint_f"]))
    p.anchor("wheel_left", (c["hub_x"], plat.hub_y, c["van_axle"]))
    p.anchor("wheel_right", (-c["hub_x"], plat.hub_y, c["van_axle"]))
    w, y0, yb, yt = outline(c["van_tail"] + 0.03)[:4]
    p.anchor("light_left", (0.92 * w, 0.98, c["van_tail"] + 0.03))
    p.anchor("light_right", (-0.92 * w, 0.98, c["van_tail"] + 0.03))
    p.anchor("bumper", (0, y0 + 0.10, c["van_tail"] + 0.05))
    for sgn, sname in ((1, "left"), (-1, "right")):
        p.anchor(f"mirror_{sname}", (sgn * (c["w"] - 0.03), 1.20, c["joint_f"] - 0.12))
    p.anchor("roof", (0, c["roof"] - 0.015, -0.90))
    p.key("wide", plat.wide)
    p.key("round", plat.round)
    p.key("tall", lambda q: plat.tall(q, 0.38))  # high roof
    p.key("long", ramp_z(c["van_axle"] - 0.45, c["van_tail"], -0.70))
    return p


# ---------------------------------------------------------------- wheels (origin: hub centre)
RIM_R = 0.19       # rim radius (= tyre bead) at rim_size 0
RIM_GROWS = 0.05   # rim_size 1: rim radius 0.24, thinner sidewall; the tyre's outside stays


def radial(p, r_new_fn):
    r = math.hypot(p.y, p.z)
    if r < 1e-9:
        return Vector(p)
    k = r_new_fn(r) / r
    return Vector((p.x, p.y * k, p.z * k))


def tyre(name, outer, width, blocks):
    p = Part(name)
    hw = width / 2
    ri = RIM_R - 0.004
    prof = [(ri, -hw * 0.80), (ri + 0.02, -hw), (outer - 0.05, -hw), (outer - 0.012, -hw * 0.92),
            (outer, -hw * 0.70), (outer, hw * 0.70), (outer - 0.012, hw * 0.92), (outer - 0.05, hw),
            (ri + 0.02, hw), (ri, hw * 0.80), (ri, -hw * 0.80)]
    faces = p.revolve(prof, segments=40, color=TYRE)
    # Tread: every other block stands proud; offroad tyres get deep lugs.
    depth = 0.018 if blocks else 0.006
    seg_verts = {}
    for f in faces:
        for v in f.verts:
            r = math.hypot(v.co.y, v.co.z)
            if r > outer - 0.013:
                a = math.atan2(v.co.z, v.co.y)
                seg = int(round(a / (2 * math.pi) * 40)) % 40
                seg_verts.setdefault(v, seg)
    bottom = 20  # the segment straight below the hub stays on the outer radius: wheels touch y = 0
    for v, seg in seg_verts.items():
        if ((seg - bottom) // (1 if blocks else 2)) % 2 == 1:
            v.co = radial(v.co, lambda r: r - depth)
    p.key("wide", lambda q: Vector((q.x * 1.18, q.y, q.z)))
    p.key("rim_size", lambda q: radial(q, lambda r: r + RIM_GROWS * clamp((outer - r) / (outer - RIM_R))))
    return p


def rim(name, style):
    p = Part(name)
    hw = 0.085
    r = RIM_R
    # Barrel with a lip on the outer (+x) side, dish towards the hub.
    barrel = [(r - 0.012, -hw), (r, -hw), (r, hw - 0.012), (r + 0.012, hw - 0.004), (r + 0.010, hw + 0.004),
              (r - 0.018, hw + 0.002), (r - 0.03, hw - 0.03), (r - 0.03, -hw + 0.01), (r - 0.012, -hw)]
    p.revolve(barrel, segments=36, color=RIM)
    p.revolve([(0.0, hw - 0.012), (0.055, hw - 0.012), (0.06, hw + 0.01), (0.03, hw + 0.025), (0.0, hw + 0.028)],
              segments=24, color=CHROME)  # hub cap
    face_x = hw - 0.02
    if style == "steel":
        p.revolve([(0.0, face_x - 0.03), (r - 0.025, face_x - 0.03), (r - 0.025, face_x - 0.01),
                   (0.10, face_x + 0.005), (0.0, face_x + 0.005)], segments=36, color=RIM)
        for i in range(8):  # cooling holes, dark inserts in the dish
            a = 2 * math.pi * i / 8
            p.box((face_x + 0.004, 0.135 * math.cos(a), 0.135 * math.sin(a)), (0.006, 0.035, 0.035), TYRE, bevel=0.008, segments=1)
    else:
        n = 5 if style == "spoke5" else 10
        width = 0.05 if style == "spoke5" else 0.022
        for i in range(n):
            a = 2 * math.pi * i / n + (0.08 if style == "sport" and i % 2 else 0)
            tmp = bmesh.new()
            bmesh.ops.create_cube(tmp, size=1.0)
            for v in tmp.verts:
                rr = lerp(0.045, r - 0.02, v.co.y + 0.5)
                t = v.co.z * width * (1.3 - 0.5 * (v.co.y + 0.5))
                x = face_x + v.co.x * 0.03 - 0.018 * (v.co.y + 0.5)
                v.co = Vector((x, rr * math.cos(a) - t * math.sin(a), rr * math.sin(a) + t * math.cos(a)))
            bmesh.ops.bevel(tmp, geom=list(tmp.edges), offset=0.004, segments=1, affect='EDGES', clamp_overlap=True)
            p.merge(tmp, RIM)
        p.revolve([(0.0, face_x - 0.03), (0.06, face_x - 0.03), (0.065, face_x + 0.01), (0.0, face_x + 0.012)],
                  segments=24, color=RIM)
        # Dark disc behind the spokes: brake and the inside of the wheel.
        p.revolve([(0.0, -0.02), (r - 0.03, -0.02), (r - 0.03, 0.0), (0.0, 0.0)], segments=32, color=TYRE)
    p.key("wide", lambda q: Vector((q.x * 1.18, q.y, q.z)))
    p.key("rim_size", lambda q: radial(q, lambda rr: rr * (RIM_R + RIM_GROWS) / RIM_R))
    return p


def fender_flare():
    """Black arch extension for the left wheel (mirror it for the right); origin at the hub."""
    p = Part("fender_flare")
    # At the body side: hub x + 0.16 on the truck platform, extending 5 cm outwards.
    prof = [(0.44, 0.14), (0.52, 0.15), (0.53, 0.19), (0.50, 0.215), (0.445, 0.20), (0.44, 0.14)]
    p.revolve(prof, segments=28, color=RUBBER, arc=(math.radians(-100), math.radians(100)))
    # The body widens by 10 % about the car's centre line and carries the hub along; relative to
    # the hub the side surface then moves out by 10 % of the flare's own x.
    p.key("wide", lambda q: Vector((q.x * 1.10, q.y, q.z)))
    return p


# ---------------------------------------------------------------- lights (origin: mounting point)
def scale_about(q, sx=1.0, sy=1.0, sz=1.0):
    return Vector((q.x * sx, q.y * sy, q.z * sz))


def lamp_keys(p, width, height):
    """Lamps follow their host's `wide`, `round` and `long` with their own meaning: a wider lamp,
    rounder corners, a deeper lens."""
    p.key("wide", lambda q: scale_about(q, sx=1.15))
    p.key("round", lambda q: Vector((q.x * (1 - 0.25 * (abs(q.y) / (height / 2)) ** 2 * (abs(q.x) / (width / 2)) ** 2),
                                     q.y * (1 - 0.2 * (abs(q.x) / (width / 2)) ** 4), q.z)))
    p.key("long", lambda q: scale_about(q, sz=1.4))


def headlight(name, shape):
    p = Part(name)
    if shape == "round":  # two round lamps side by side, as on trucks and vans
        for cx, rr in ((-0.05, 0.075), (0.13, 0.055)):
            p.revolve([(0.0, -0.04), (rr + 0.01, -0.04), (rr + 0.012, 0.035), (rr, 0.045), (0.0, 0.06)],
                      segments=24, axis="z", center=(cx, 0, 0), color=HEADLAMP)
            p.revolve([(rr + 0.004, 0.03), (rr + 0.02, 0.032), (rr + 0.02, 0.05), (rr + 0.004, 0.052), (rr + 0.004, 0.03)],
                      segments=24, axis="z", center=(cx, 0, 0), color=CHROME)
        lamp_keys(p, 0.40, 0.16)
    else:  # slim lens with an indicator at the outer (+x) end
        p.box((-0.02, 0, 0.0), (0.26, 0.075, 0.10), HEADLAMP, bevel=0.025, segments=3)
        p.box((0.125, -0.005, -0.005), (0.05, 0.05, 0.09), INDICATOR, bevel=0.015)
        p.box((-0.05, 0.0, 0.046), (0.10, 0.035, 0.01), CHROME, bevel=0.004)  # reflector
        lamp_keys(p, 0.30, 0.075)
    return p


def taillight(name, shape):
    p = Part(name)
    if shape == "bar":  # vertical lamp on the corner of a pickup or van
        p.box((0, 0, 0), (0.08, 0.34, 0.08), TAILLAMP, bevel=0.02, segments=3)
        p.box((0, -0.11, -0.037), (0.07, 0.08, 0.012), INDICATOR, bevel=0.004)
        p.box((0, 0.13, -0.037), (0.07, 0.05, 0.012), REVERSING, bevel=0.004)  # reversing lamp
        lamp_keys(p, 0.08, 0.34)
    else:
        p.box((0, 0, 0), (0.30, 0.09, 0.08), TAILLAMP, bevel=0.025, segments=3)
        p.box((0.10, 0, -0.038), (0.07, 0.06, 0.01), INDICATOR, bevel=0.004)
        lamp_keys(p, 0.30, 0.09)
    return p


# ---------------------------------------------------------------- bumpers (origin: mounting point)
def bumper(name, plat, half_width, host_round, facing, height, depth, mount_at, style):
    """A bar across the nose or tail that bends back at its ends; its `wide` and `round` are the
    host body's own keys around the mounting point, so it keeps hugging the body."""
    p = Part(name, offset=mount_at)
    xs = [half_width * (i / 16 - 1) for i in range(33)]
    rings = []
    for x in xs:
        u = abs(x) / half_width
        back = -facing * 0.30 * u ** 5
        zc = facing * depth * 0.35 + back
        pts = []
        for a in range(16):
            t = 2 * math.pi * a / 16
            cy, cz = math.cos(t), math.sin(t)
            # rounded rectangle cross-section (superellipse)
            yy = math.copysign(abs(cy) ** 0.4, cy) * height / 2
            zz = math.copysign(abs(cz) ** 0.4, cz) * depth / 2 * (1 - 0.3 * u ** 4)
            pts.append((x, yy, zc + zz))
        rings.append(pts)
    p.loft(rings)
    p.details()
    if style == "car":
        p.box((0, -height * 0.30, facing * (depth * 0.85)), (1.2 * half_width, height * 0.35, 0.03), PLASTIC, bevel=0.01)
        p.box((0, height * 0.12, facing * (depth * 0.86)), (0.50, 0.11, 0.012), PLATE, bevel=0.004)
    else:  # truck: steel bar with a step plate
        p.box((0, height * 0.52, facing * depth * 0.3), (1.4 * half_width, 0.02, depth * 0.9), CHROME, bevel=0.006)
        p.box((0, height * 0.0, facing * (depth * 0.86)), (0.52, 0.11, 0.012), PLATE, bevel=0.004)

    def colours(c, n):
        return PRIMARY if style == "car" else CHROME
    p.color_fn = colours
    anchor = Vector(mount_at)
    p.key("wide", follow(plat.wide, anchor))
    p.key("round", follow(host_round, anchor))
    p.key("long", lambda q: q + Vector((0, 0, facing * 0.05 * clamp(facing * (q.z - anchor.z) / depth + 0.5))))
    return p


def car_nose_round(q):
    c = CAR
    return CAR_PLAT.round(Vector((q.x * (1 - 0.07 * smooth((q.z - c["axle_f"]) / (c["nose"] - c["axle_f"])) ** 2), q.y, q.z)))


def car_tail_round(q):
    c = CAR
    tail = c["tail"]["hatch"]
    return CAR_PLAT.round(Vector((q.x * (1 - 0.05 * smooth((c["axle_r"] - q.z) / (c["axle_r"] - tail)) ** 2), q.y, q.z)))


# ---------------------------------------------------------------- small parts
def side_mirror():
    """Left door mirror (mirror it for the right); origin where the arm meets the door."""
    p = Part("side_mirror")
    p.box((0.06, 0.0, 0.0), (0.12, 0.035, 0.05), PRIMARY, bevel=0.012)
    p.box((0.17, 0.04, -0.01), (0.16, 0.11, 0.08), PRIMARY, bevel=0.03, segments=3)
    p.box((0.17, 0.04, -0.052), (0.13, 0.085, 0.008), CHROME, bevel=0.003)
    p.key("wide", lambda q: q + Vector((0.05 * smooth(q.x / 0.12), 0, 0)))  # longer arm
    p.key("long", lambda q: scale_about(q, sz=1.3))
    return p


def door_handle():
    p = Part("door_handle")
    p.box((0.008, 0, 0), (0.02, 0.028, 0.15), CHROME, bevel=0.008, segments=2)
    p.box((0.001, 0, 0), (0.004, 0.04, 0.17), SECONDARY, bevel=0.001, segments=1)
    p.key("wide", lambda q: Vector((q.x * 1.5, q.y, q.z)))
    p.key("long", lambda q: scale_about(q, sz=1.25))
    return p


def spoiler(name, style):
    p = Part(name)
    if style == "lip":  # a ducktail lip across the hatch or trunk edge
        rings = []
        for i in range(25):
            x = 0.62 * (i / 12 - 1)
            u = abs(x) / 0.62
            h = 0.05 * (1 - u ** 6) + 0.004
            rings.append([(x, 0.0, 0.02), (x, 0.0, -0.10), (x, h, -0.14 * (1 - 0.3 * u ** 2)), (x, h * 0.6, 0.0)])
        p.loft(rings)
        p.color_fn = lambda c, n: SECONDARY
        p.key("tall", lambda q: Vector((q.x, q.y * 1.8, q.z)))
        p.key("long", lambda q: Vector((q.x, q.y, q.z * 1.4)))
    else:  # a wing on two uprights
        for sgn in (1, -1):
            p.box((sgn * 0.42, 0.10, -0.06), (0.02, 0.20, 0.10), SECONDARY, bevel=0.006)
        rings = []
        for i in range(21):
            x = 0.72 * (i / 10 - 1)
            prof = [(0.21, 0.0), (0.205, 0.015), (0.195, 0.022), (0.19, -0.08), (0.205, -0.20), (0.21, -0.22),
                    (0.215, -0.20), (0.215, -0.05)]
            rings.append([(x, y, z) for (y, z) in prof])
        p.loft(rings)
        for sgn in (1, -1):  # end plates
            p.box((sgn * 0.725, 0.205, -0.10), (0.01, 0.08, 0.26), SECONDARY, bevel=0.003)
        p.color_fn = lambda c, n: SECONDARY
        p.key("tall", lambda q: q + Vector((0, 0.08 * clamp(q.y / 0.19), 0)))
        p.key("long", lambda q: Vector((q.x, q.y, q.z * 1.35)))
    return p


def hood_scoop():
    p = Part("hood_scoop")
    rings = []
    for i in range(14):
        z = lerp(-0.25, 0.20, i / 13)
        t = i / 13
        h = 0.075 * math.sin(math.pi * min(1.0, t * 1.15) * 0.5) ** 0.7 if t < 0.87 else 0.075
        w = 0.24 * (1 - 0.25 * (1 - t))
        rings.append([(0.0, -0.01, z), (w, -0.01, z), (w * 1.0, h * 0.6, z), (w * 0.8, h, z),
                      (0.0, h * 1.05, z), (-w * 0.8, h, z), (-w, h * 0.6, z), (-w, -0.01, z)])
    p.loft(rings)
    p.details()
    p.box((0, 0.04, 0.195), (0.38, 0.05, 0.012), TYRE, bevel=0.004)  # intake opening
    p.key("tall", lambda q: Vector((q.x, q.y * 1.6 if q.y > 0 else q.y, q.z)))
    return p


def roof_rack():
    p = Part("roof_rack")
    for sgn in (1, -1):
        p.box((sgn * 0.52, 0.06, 0.0), (0.035, 0.03, 1.30), CHROME, bevel=0.012)
        for z in (-0.62, 0.0, 0.62):
            p.box((sgn * 0.52, 0.025, z), (0.05, 0.05, 0.07), SECONDARY, bevel=0.01)
    for z in (-0.35, 0.35):
        p.box((0, 0.085, z), (1.10, 0.025, 0.05), SECONDARY, bevel=0.01)
    p.key("tall", lambda q: q + Vector((0, 0.05 * clamp(q.y / 0.04), 0)))
    p.key("long", lambda q: Vector((q.x, q.y, q.z * 1.3)))
    return p


def exhaust():
    """A pipe pointing backwards (-z) from its mounting point under the rear."""
    p = Part("exhaust")
    p.revolve([(0.0, 0.10), (0.028, 0.10), (0.028, -0.05), (0.040, -0.07), (0.042, -0.16), (0.034, -0.16),
               (0.03, -0.10), (0.0, -0.10)], segments=20, axis="z", color=CHROME)
    p.key("wide", lambda q: Vector((q.x * 1.35, q.y * 1.35, q.z)))
    p.key("round", lambda q: radial_z(q, 1.15) if q.z < -0.06 else Vector(q))
    p.key("long", lambda q: q + Vector((0, 0, -0.08 * clamp((0.10 - q.z) / 0.26))))
    return p


def radial_z(q, k):
    return Vector((q.x * k, q.y * k, q.z))


def tow_hitch():
    """A tow bar pointing backwards with its ball; anchor `ball` is where a trailer couples."""
    p = Part("tow_hitch")
    p.box((0, 0.0, -0.06), (0.07, 0.07, 0.22), SECONDARY, bevel=0.01)
    p.box((0, 0.04, -0.17), (0.035, 0.09, 0.035), SECONDARY, bevel=0.008)
    p.revolve([(0.0, -0.03), (0.02, -0.028), (0.026, 0.0), (0.02, 0.02), (0.0, 0.026)], segments=16, axis="y",
              center=(0, 0.09, -0.17), color=CHROME)
    p.anchor("ball", (0, 0.10, -0.17))
    p.key("long", lambda q: q + Vector((0, 0, -0.12 * clamp((0.0 - q.z) / 0.10))))
    return p


def cargo_crate():
    """A wooden crate, 0.5 m a side, origin at the bottom centre."""
    p = Part("cargo_crate")
    wood, dark = (0.62, 0.45, 0.25), (0.42, 0.30, 0.16)
    p.box((0, 0.25, 0), (0.48, 0.48, 0.48), wood, bevel=0.01, segments=1)
    for y in (0.08, 0.25, 0.42):  # slats
        for sgn in (1, -1):
            p.box((sgn * 0.243, y, 0), (0.012, 0.07, 0.46), dark, bevel=0.003, segments=1)
            p.box((0, y, sgn * 0.243), (0.46, 0.07, 0.012), dark, bevel=0.003, segments=1)
    p.key("tall", lambda q: Vector((q.x, q.y * 1.4, q.z)))
    return p


# ---------------------------------------------------------------- trailer (origin: coupling)
# The trailer is sized for the pickup's tow hitch: the coupling sits this high above the ground.
TRAILER_COUPLING_Y = 0.58


def trailer():
    p = Part("trailer")
    hub_y = TYRE_R - TRAILER_COUPLING_Y
    axle_z = -2.25
    # Box body with a rounded top, lofted from front to back.
    front, back = -0.95, -3.35
    rings = []
    for z in stations(front, back, 0.12):
        w, y0, yb, yt = 0.82, 0.52, 1.02, 1.22
        rings.append(ring((w, y0, yb, yt), z, Vector((0, TRAILER_COUPLING_Y, 0))))
    p.loft(rings)
    p.details()
    # Drawbar, coupling, mudguards, lamps.
    p.box((0, 0.0, -0.55), (0.08, 0.07, 1.00), SECONDARY, bevel=0.01)
    p.box((0, 0.0, -0.02), (0.09, 0.05, 0.12), SECONDARY, bevel=0.015)
    for sgn in (1, -1):
        p.box((sgn * 0.83, hub_y + TYRE_R + 0.06, axle_z), (0.26, 0.025, 0.80), SECONDARY, bevel=0.01)
        p.box((sgn * 0.66, 0.52 - TRAILER_COUPLING_Y + 0.06, back - 0.02), (0.22, 0.07, 0.04), TAILLAMP, bevel=0.01)
    p.color_fn = lambda c, n: PRIMARY if c.y > 0.52 - TRAILER_COUPLING_Y + 0.08 else SECONDARY
    p.anchor("wheel_left", (0.80, hub_y, axle_z))
    p.anchor("wheel_right", (-0.80, hub_y, axle_z))
    p.key("wide", lambda q: Vector((q.x * 1.10, q.y, q.z)))
    p.key("tall", lambda q: q + Vector((0, 0.30 * clamp((q.y - (0.9 - TRAILER_COUPLING_Y)) / 0.3), 0)))
    p.key("long", ramp_z(axle_z - 0.3, back, -0.6))
    return p


# ---------------------------------------------------------------- main
# What some parts call the colours they share with others (see ROAD_MATERIALS for the rest).
PART_MATERIALS = {
    "car_front": {PLASTIC: "plastic.grille", CHROME: "chrome.grille"},
    "truck_front": {PLASTIC: "plastic.grille", CHROME: "chrome.grille"},
    "pickup_bed": {PLASTIC: "plastic.bedliner"},
    "rim_spoke5": {CHROME: "chrome.hubcap", TYRE: "plastic.dish"},
    "rim_sport": {CHROME: "chrome.hubcap", TYRE: "plastic.dish"},
    "rim_steel": {CHROME: "chrome.hubcap", TYRE: "plastic.dish"},
    "fender_flare": {RUBBER: "plastic.flare"},
    "bumper_front": {PLASTIC: "plastic.bumper", CHROME: "chrome.bumper"},
    "bumper_rear": {PLASTIC: "plastic.bumper", CHROME: "chrome.bumper"},
    "bumper_truck_front": {PLASTIC: "plastic.bumper", CHROME: "chrome.bumper"},
    "bumper_truck_rear": {PLASTIC: "plastic.bumper", CHROME: "chrome.bumper"},
    "headlight": {CHROME: "chrome.reflector"},
    "headlight_round": {CHROME: "chrome.bezel"},
    "side_mirror": {CHROME: "glass.mirror"},
    "door_handle": {CHROME: "chrome.handle"},
    "hood_scoop": {TYRE: "plastic.intake"},
    "roof_rack": {CHROME: "chrome.rail"},
    "exhaust": {CHROME: "chrome.exhaust"},
    "tow_hitch": {CHROME: "chrome.ball"},
    "cargo_crate": {(0.62, 0.45, 0.25): "wood.crate", (0.42, 0.30, 0.16): "wood.batten"},
}


def all_parts():
    for part in road_parts():
        part.materials = {**ROAD_MATERIALS, **PART_MATERIALS.get(part.name, {})}
        yield part


def road_parts():
    c, t = CAR, TRUCK
    yield car_front()
    yield car_cabin(4)
    yield car_cabin(2)
    yield car_rear("hatch")
    yield car_rear("sedan")
    yield sports_front()
    yield sports_cabin()
    yield sports_rear()
    yield truck_front()
    yield pickup_cab()
    yield pickup_bed()
    yield van_body("van")
    yield van_body("bus")
    yield tyre("tyre", TYRE_R, 0.20, blocks=False)
    yield tyre("tyre_offroad", OFFROAD_R, 0.25, blocks=True)
    yield rim("rim_spoke5", "spoke5")
    yield rim("rim_sport", "sport")
    yield rim("rim_steel", "steel")
    yield fender_flare()
    front_y0 = car_outline("hatch")(c["nose"] - 0.05)[1]
    yield bumper("bumper_front", CAR_PLAT, 0.84, car_nose_round, 1, 0.17, 0.16, (0, front_y0 + 0.10, c["nose"] - 0.05), "car")
    rear_y0 = car_outline("hatch")(c["tail"]["hatch"] + 0.05)[1]
    yield bumper("bumper_rear", CAR_PLAT, 0.82, car_tail_round, -1, 0.17, 0.16, (0, rear_y0 + 0.10, c["tail"]["hatch"] + 0.05), "car")
    ty0 = truck_outline("pickup")(t["nose"] - 0.05)[1]
    yield bumper("bumper_truck_front", TRUCK_PLAT, 0.98, TRUCK_PLAT.round, 1, 0.22, 0.18, (0, ty0 + 0.10, t["nose"] - 0.05), "truck")
    yield bumper("bumper_truck_rear", TRUCK_PLAT, 0.96, TRUCK_PLAT.round, -1, 0.20, 0.16, (0, 0.54, t["bed_tail"] + 0.05), "truck")
    yield headlight("headlight", "slim")
    yield headlight("headlight_round", "round")
    yield taillight("taillight", "slim")
    yield taillight("taillight_bar", "bar")
    yield side_mirror()
    yield door_handle()
    yield spoiler("spoiler_lip", "lip")
    yield spoiler("spoiler_wing", "wing")
    yield hood_scoop()
    yield roof_rack()
    yield exhaust()
    yield tow_hitch()
    yield cargo_crate()
    yield trailer()
    yield from make_ship_parts.ship_parts(sys.modules[__name__])


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    formats = ("dae", "glb")
    if "--format" in argv:
        i = argv.index("--format")
        choice = argv[i + 1] if i + 1 < len(argv) else ""
        formats = {"dae": ("dae",), "glb": ("glb",), "both": ("dae", "glb")}.get(choice)
        if formats is None:
            sys.exit(f"make_parts: --format takes dae, glb or both, not '{choice}'")
        del argv[i:i + 2]
    folder = os.path.abspath(argv[0] if argv else os.path.dirname(os.path.abspath(__file__)))
    only = set(argv[1:])
    os.makedirs(folder, exist_ok=True)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    report = []
    built = set()
    for part in all_parts():
        built.add(part.name)
        if only and part.name not in only:
            part.body.free()
            part.extras.free()
            continue
        finish_and_export(part, folder, report, formats)
    unknown = sorted(only - built)
    if unknown:
        sys.exit(f"make_parts: no part named {', '.join(unknown)}; the parts are: {', '.join(sorted(built))}")
    print(f"{'part':24} {'tris':>6}  keys / anchors (keys that move them)")
    for name, tris, keys, anchors, moved in report:
        print(f"{name:24} {tris:6}  keys: {', '.join(keys) or '-'}")
        for a in anchors:
            print(f"{'':32} {a}: {', '.join(moved.get(a, [])) or 'fixed'}")


main()
