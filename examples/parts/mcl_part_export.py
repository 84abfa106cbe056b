"""Exports a Blender object as an MCL part in glTF 2.0 (.glb, or .gltf + .bin) with Blender's own
glTF exporter, set up so that the file follows the MCL convention (docs/parts.md, "glTF parts from
Blender"), and lists what the part exposes.

As an add-on (Edit > Preferences > Add-ons > Install..., pick this file): File > Export > MCL part (.glb).
From the command line:
    blender -b model.blend -P examples/parts/mcl_part_export.py -- OUT.glb [object name]
Without an object name the selected objects are exported (else the active one). Every exported
object takes its descendants along: child meshes are merged into the part, child empties are
static anchors.

What the convention needs from the exporter, and what this script does about it:
- The paint layer is the mesh's render colour layer (the camera icon in Object Data > Color
  Attributes); the exporter writes it as COLOR_0. Without one, the layer the COLLADA reader would
  take (`paint`, else `Col`, else the first) is exported as the paint layer.
- Every other colour layer is an anchor and must become the custom attribute `_` + its name in
  upper case. Blender 3.4's exporter does that by itself; from 3.5 on, the exporter keeps only
  attributes whose names start with `_` (and upper-cases them), so the layers are exported as
  `_` + name. Both give the same file.
- Blender 3.4's exporter writes a face-corner colour layer wrongly as COLOR_0 (the vertex with
  index i gets the colour of corner i; fixed in 3.5). On 3.4 the paint layer is therefore
  exported as a per-vertex layer: vertices whose corners differ in paint are split first, and
  the split vertices keep the normals they had, so the file renders as the object does.
- Shape keys become morph targets (positions only; named by mesh.extras.targetNames); no
  animations, cameras, lights, sparse accessors or Draco compression; materials as Blender
  exports them. Options are passed only when the running exporter has them (the names changed
  between 3.4, 4.2 and 5.x).
All changes are made on a temporary copy of each mesh; the scene is left as it was.
"""
import math
import os
import re
import sys

import bmesh
import bpy
from bpy.props import StringProperty
from bpy_extras.io_utils import ExportHelper
from mathutils import Vector

bl_info = {
    "name": "MCL part (.glb)",
    "author": "MCL",
    "version": (1, 0, 0),
    "blender": (3, 4, 0),
    "location": "File > Export > MCL part (.glb)",
    "description": "Exports the selected object as an MCL part (glTF 2.0 with colour anchors and shape keys)",
    "category": "Import-Export",
}

# Colour layers never treated as paint or anchors: none. Attributes the exporter never writes.
_INTERNAL_ATTRIBUTES = {"material_index", "position", "sharp_face", "sharp_edge", "crease", "UVMap"}
_ANCHOR_NAME = re.compile(r"^[a-z_][a-z0-9_]*$")


# ---------------------------------------------------------------- the running exporter
def exporter_version():
    """The version of the glTF add-on (io_scene_gltf2) that Blender runs, (0, 0, 0) if unknown."""
    try:
        import io_scene_gltf2
        return tuple(io_scene_gltf2.bl_info["version"])
    except Exception:  # not installed, or a build without bl_info
        return (0, 0, 0)


def exporter_options():
    """The Python names of the options the running glTF exporter has."""
    return {p.identifier for p in bpy.ops.export_scene.gltf.get_rna_type().properties}


def exporter_keeps_only_underscore_attributes():
    """From 3.5 on the exporter writes a custom attribute only when its name starts with `_`."""
    version = exporter_version()
    return version >= (3, 5, 0) or version == (0, 0, 0) and "export_vertex_color" in exporter_options()


def exporter_has_corner_colour_bug():
    """Blender 3.4's exporter (io_scene_gltf2 3.4.x) takes corner colour i for vertex i in COLOR_0."""
    return (3, 4, 0) <= exporter_version() < (3, 5, 0)


def export_settings(filepath):
    """The options for bpy.ops.export_scene.gltf, only those the running exporter has."""
    wanted = {
        "filepath": filepath,
        "export_format": "GLTF_SEPARATE" if filepath.lower().endswith(".gltf") else "GLB",
        "use_selection": True,
        "use_visible": False,
        "use_renderable": False,
        "use_active_collection": False,
        "export_yup": True,                  # +Y Up
        "export_apply": False,               # Apply Modifiers: off, it would drop the shape keys
        "export_normals": True,
        "export_tangents": False,
        "export_materials": "EXPORT",
        # Vertex colours: 3.4-4.0 'Vertex Colors' (a dummy in 4.1) ...
        "export_colors": True,
        # ... 4.2 and later: 'Use Vertex Color' = Active, 'Export All Vertex Colors' off (it would
        # write the anchor layers as nameless COLOR_1...), 'Export Active Vertex Color When No Material'.
        "export_vertex_color": "ACTIVE",
        "export_all_vertex_colors": False,
        "export_active_vertex_color_when_no_material": True,
        "export_attributes": True,           # Attributes: the anchor layers
        "export_morph": True,                # Shape Keys
        "export_morph_normal": False,        # Shape Key Normals: the reader derives them
        "export_morph_tangent": False,
        "export_try_sparse_sk": False,       # 4.0+: plain accessors for the morph targets
        "export_try_omit_sparse_sk": False,
        "export_animations": False,
        "export_skins": False,
        "export_cameras": False,
        "export_lights": False,
        "export_extras": False,
        "export_draco_mesh_compression_enable": False,
        "use_mesh_edges": False,
        "use_mesh_vertices": False,
        "export_gpu_instances": False,
        "export_hierarchy_flatten_objs": False,
        "will_save_settings": False,
    }
    have = exporter_options()
    return {k: v for k, v in wanted.items() if k in have}


# ---------------------------------------------------------------- what a part holds
def export_objects(roots):
    """The roots and all their descendants, in a stable order."""
    out = []
    for root in roots:
        for o in [root] + sorted(root.children_recursive, key=lambda c: c.name):
            if o not in out:
                out.append(o)
    return out


def paint_layer_name(mesh):
    """The layer exported as COLOR_0: the render colour layer, else the COLLADA reader's choice."""
    ca = mesh.color_attributes
    if len(ca) == 0:
        return None
    if 0 <= ca.render_color_index < len(ca):
        return ca[ca.render_color_index].name
    names = [a.name for a in ca]
    for name in ("paint", "Col"):
        if name in names:
            return name
    return names[0]


def anchor_name_of_layer(layer_name):
    """The anchor name a reader gets for a colour layer: `_` + upper case, then one `_` off and lower case."""
    return ("_" + layer_name.upper())[1:].lower()


def shape_key_names(mesh):
    keys = mesh.shape_keys
    if keys is None:
        return []
    return [k.name for k in keys.key_blocks if k != k.relative_key and not k.mute]


def check_part(objects, scene):
    """Warnings about what breaks the convention, as a list of strings."""
    warnings = []
    if abs(scene.unit_settings.scale_length - 1.0) > 1e-9:
        warnings.append(f"the scene's unit scale is {scene.unit_settings.scale_length:g}: the glTF exporter does not "
                        f"apply it (the COLLADA exporter writes it as <unit>), so the part is read in Blender units as metres")
    meshes = [o for o in objects if o.type == "MESH"]
    if not meshes:
        warnings.append("no mesh among the exported objects")
    anchor_layers = {}
    for o in objects:
        if o.type not in ("MESH", "EMPTY"):
            warnings.append(f"'{o.name}' is a {o.type.lower()}: not exported")
    for o in meshes:
        me = o.data
        ca = me.color_attributes
        if o.modifiers:
            warnings.append(f"'{o.name}' has modifiers ({', '.join(m.name for m in o.modifiers)}): they are not applied "
                            f"(applying them would drop the shape keys)")
        if (4, 1, 0) <= exporter_version() < (4, 2, 0) and any(s.material for s in o.material_slots):
            warnings.append(f"'{o.name}' has a material: the glTF exporter of Blender 4.1 writes COLOR_0 only when the "
                            f"material's node tree uses the colour layer (a Color Attribute node); 4.2 and later "
                            f"are told to write the render layer")
        if len(ca) and not (0 <= ca.render_color_index < len(ca)):
            warnings.append(f"'{o.name}' has no render colour layer: '{paint_layer_name(me)}' is exported as the paint layer")
        paint = paint_layer_name(me)
        for a in ca:
            if a.name == paint:
                continue
            anchor = anchor_name_of_layer(a.name)
            anchor_layers.setdefault(anchor, set()).add(a.name)
            if a.name != a.name.lower():
                warnings.append(f"colour layer '{a.name}' of '{o.name}' has upper-case letters: glTF readers see the anchor "
                                f"'{anchor}' (the .dae keeps '{a.name}'); name it in lower case")
            if not a.name.isascii() or not _ANCHOR_NAME.match(anchor):
                warnings.append(f"colour layer '{a.name}' of '{o.name}' is not a plain name ([a-z_][a-z0-9_]*): "
                                f"the exporter upper-cases it as Python does, readers lower-case only ASCII letters")
        for a in ca:
            if a.data_type == "FLOAT_COLOR":
                warnings.append(f"colour layer '{a.name}' of '{o.name}' holds float colours: Blender's COLLADA exporter "
                                f"leaves such layers out, so a .dae of this object would lack it")
        if me.shape_keys:
            for k in me.shape_keys.key_blocks:
                if k.mute and k != k.relative_key:
                    warnings.append(f"shape key '{k.name}' of '{o.name}' is muted: the exporter leaves it out")
                if k.relative_key != me.shape_keys.key_blocks[0] and k != k.relative_key:
                    warnings.append(f"shape key '{k.name}' of '{o.name}' is relative to '{k.relative_key.name}', not to the "
                                    f"basis: glTF stores it relative to the basis")
        for name in me.attributes.keys():
            attr = me.attributes[name]
            if ca.get(name) is None and name.startswith("_") and attr.domain != "EDGE":
                warnings.append(f"attribute '{name}' of '{o.name}' is not a colour layer: left out of the export")
    for anchor, layers in sorted(anchor_layers.items()):
        if len(layers) > 1:
            warnings.append(f"colour layers {', '.join(sorted(layers))} are the same anchor '{anchor}' in glTF")
    for o in objects:
        if o.type == "EMPTY" and o.name != o.name.strip():
            warnings.append(f"empty '{o.name}' has spaces around its name")
    return warnings


# ---------------------------------------------------------------- Blender's own evaluation
def to_gltf(v):
    """Blender (x, y, z) in the glTF/Y-up frame the exporter writes: (x, z, -y)."""
    return [v[0], v[2], -v[1]]


def luminance(c):
    return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]


def evaluate(objects, weights=None, depsgraph=None):
    """Blender's evaluation of the part at the given shape-key weights ({name: value}, others 0):
    world-space bounding box, colour anchors (mean of the distinct vertices white, luminance >= 0.5
    of the displayed (sRGB) colour, in any corner of the layer) and empties, all in the glTF frame."""
    weights = weights or {}
    meshes = [o for o in objects if o.type == "MESH"]
    saved = []
    muted = [m for o in meshes for m in o.modifiers if m.show_viewport]
    for m in muted:  # the export leaves modifiers out, so does its evaluation
        m.show_viewport = False
    for o in meshes:
        if o.data.shape_keys:
            for k in o.data.shape_keys.key_blocks[1:]:
                saved.append((k, k.value, k.slider_min, k.slider_max))
                k.slider_min, k.slider_max = -10.0, 10.0
                k.value = float(weights.get(k.name, 0.0))
    bpy.context.view_layer.update()
    dg = depsgraph or bpy.context.evaluated_depsgraph_get()
    lo = [math.inf] * 3
    hi = [-math.inf] * 3
    white = {}
    for o in meshes:
        ev = o.evaluated_get(dg)
        me = ev.to_mesh()
        world = ev.matrix_world
        pos = [world @ v.co for v in me.vertices]
        for p in pos:
            q = to_gltf(p)
            lo = [min(a, b) for a, b in zip(lo, q)]
            hi = [max(a, b) for a, b in zip(hi, q)]
        paint = paint_layer_name(o.data)
        for a in me.color_attributes:
            if a.name == paint:
                continue
            verts = set()
            if a.domain == "POINT":
                verts = {i for i, d in enumerate(a.data) if luminance(d.color_srgb) >= 0.5}
            else:
                verts = {me.loops[i].vertex_index for i, d in enumerate(a.data) if luminance(d.color_srgb) >= 0.5}
            white.setdefault(anchor_name_of_layer(a.name), []).extend(pos[i] for i in sorted(verts))
        ev.to_mesh_clear()
    anchors = {}
    for name, pts in sorted(white.items()):
        if pts:
            anchors[name] = to_gltf(sum(pts, Vector()) / len(pts))
    statics = {o.name: to_gltf(o.matrix_world.translation) for o in objects if o.type == "EMPTY"}
    for k, value, smin, smax in saved:
        k.value = value
        k.slider_min, k.slider_max = smin, smax
    for m in muted:
        m.show_viewport = True
    bpy.context.view_layer.update()
    return {"bbox": {"min": lo, "max": hi}, "anchors": anchors, "static_anchors": dict(sorted(statics.items()))}


# ---------------------------------------------------------------- the temporary meshes
def _split_paint_per_vertex(mesh, paint):
    """Blender 3.4: makes the paint layer per vertex. Vertices whose corners differ in paint are
    split (edges between differently painted corners first, single faces where that is not enough),
    the split vertices keep their normals, and the layer is rebuilt in the point domain."""
    ca = mesh.color_attributes
    layer = ca[paint]
    if layer.domain == "POINT":
        return
    data_type = layer.data_type
    mesh.calc_normals_split()
    normals = [Vector(l.normal) for l in mesh.loops]
    bm = bmesh.new()
    bm.from_mesh(mesh)
    if data_type == "BYTE_COLOR":
        col = bm.loops.layers.color[paint]
    else:
        col = bm.loops.layers.float_color[paint]
    orig = bm.loops.layers.int.new("__mcl_loop")
    n = 0
    for f in bm.faces:
        for l in f.loops:
            l[orig] = n
            n += 1
    orig_vert = bm.verts.layers.int.new("__mcl_vert")
    for i, v in enumerate(bm.verts):
        v[orig_vert] = i

    def key(loop):
        return tuple(round(c, 6) for c in loop[col])

    split = []
    for e in bm.edges:
        faces = e.link_faces
        if len(faces) < 2:
            continue
        for v in e.verts:
            ks = {key(l) for f in faces for l in f.loops if l.vert == v}
            if len(ks) > 1:
                split.append(e)
                break
    if split:
        bmesh.ops.split_edges(bm, edges=split)
    for v in list(bm.verts):
        groups = {}
        for l in v.link_loops:
            groups.setdefault(key(l), []).append(l.face)
        if len(groups) > 1:
            for faces in list(groups.values())[1:]:
                for f in faces:
                    bmesh.utils.face_vert_separate(f, v)
    # Splitting appends vertices in an order that is not the same on every run: put every copy
    # right after its original vertex, the copies in the order of their first corner.
    bm.verts.sort(key=lambda v: v[orig_vert] * (n + 1) + min((l[orig] for l in v.link_loops), default=-1) + 1)
    bm.verts.index_update()
    per_vertex = {}
    for f in bm.faces:
        for l in f.loops:
            per_vertex[l.vert] = tuple(l[col])
    colours = [None] * len(bm.verts)
    for v, c in per_vertex.items():
        colours[v.index] = c
    bm.to_mesh(mesh)
    bm.free()
    loop_orig = [0] * len(mesh.loops)
    mesh.attributes["__mcl_loop"].data.foreach_get("value", loop_orig)
    mesh.attributes.remove(mesh.attributes["__mcl_loop"])
    mesh.attributes.remove(mesh.attributes["__mcl_vert"])
    ca = mesh.color_attributes
    ca.remove(ca[paint])
    point = ca.new(paint, data_type, "POINT")
    for i, c in enumerate(colours):
        c = c or (1.0, 1.0, 1.0, 1.0)
        if data_type == "BYTE_COLOR":
            point.data[i].color_srgb = c  # bmesh gives byte colours as stored (sRGB)
        else:
            point.data[i].color = c
    mesh.use_auto_smooth = True
    mesh.auto_smooth_angle = math.pi
    mesh.normals_split_custom_set([normals[i] for i in loop_orig])


def _prepare_mesh(obj, notes):
    """A copy of obj's mesh that the running exporter writes by the convention."""
    original = obj.data
    mesh = original.copy()
    paint = paint_layer_name(mesh)
    ca = mesh.color_attributes
    colour_names = [a.name for a in ca]
    # Attributes that are not colour layers would be exported too (3.4: all; 3.5+: `_` ones).
    for name in list(mesh.attributes.keys()):
        attr = mesh.attributes[name]
        if name in colour_names or name.startswith(".") or name in _INTERNAL_ATTRIBUTES or attr.domain == "EDGE":
            continue
        if exporter_keeps_only_underscore_attributes() and not name.startswith("_"):
            continue
        mesh.attributes.remove(attr)
    if paint is not None:
        if exporter_has_corner_colour_bug():
            _split_paint_per_vertex(mesh, paint)
            notes.append(f"'{obj.name}': paint layer '{paint}' exported per vertex (Blender 3.4's exporter "
                         f"garbles face-corner colours in COLOR_0)")
        ca = mesh.color_attributes
        ca.render_color_index = ca.find(paint)
        ca.active_color_index = ca.find(paint)
        if exporter_keeps_only_underscore_attributes():
            for name in [a.name for a in ca if a.name != paint]:
                ca[name].name = "_" + name
            ca.render_color_index = ca.find(paint)
            ca.active_color_index = ca.find(paint)
    return mesh


def export_part(objects, filepath, verbose=True):
    """Exports `objects` (with their descendants) to filepath (.glb, or .gltf + .bin).
    Returns (settings, warnings)."""
    objects = export_objects(objects)
    scene = bpy.context.scene
    warnings = check_part(objects, scene)
    notes = []
    view_layer = bpy.context.view_layer
    selected = [o for o in view_layer.objects if o.select_get()]
    active = view_layer.objects.active
    swapped = []
    try:
        for o in objects:
            if o.type == "MESH":
                name = o.data.name
                copy = _prepare_mesh(o, notes)
                swapped.append((o, o.data, copy, name))
        for o, original, copy, name in swapped:
            o.data = copy
        # The copies take the originals' names, so the file names the meshes as the scene does.
        for o, original, copy, name in swapped:
            original.name = name + ".mcl_original"
        for o, original, copy, name in swapped:
            copy.name = name
        for o in view_layer.objects:
            o.select_set(o in objects)
        view_layer.objects.active = objects[0] if objects else None
        settings = export_settings(os.path.abspath(filepath))
        result = bpy.ops.export_scene.gltf(**settings)
        if "FINISHED" not in result:
            raise RuntimeError(f"the glTF exporter did not finish: {result}")
    finally:
        for o, original, copy, name in swapped:
            o.data = original
            bpy.data.meshes.remove(copy)
            original.name = name
        for o in view_layer.objects:
            o.select_set(o in selected)
        view_layer.objects.active = active
    if verbose:
        print_report(objects, filepath, warnings, notes)
    return settings, warnings


def print_report(objects, filepath, warnings, notes=()):
    print(f"MCL part: {filepath} (glTF exporter {'.'.join(map(str, exporter_version()))})")
    keys = []
    for o in objects:
        if o.type == "MESH":
            for k in shape_key_names(o.data):
                if k not in keys:
                    keys.append(k)
    state = evaluate(objects)
    print(f"  shape keys: {', '.join(keys) or '-'}")
    layers = {}
    paints = []
    for o in objects:
        if o.type == "MESH":
            paint = paint_layer_name(o.data)
            paints.append(f"'{paint}' of '{o.name}'" if paint else f"none on '{o.name}' (white)")
            for a in o.data.color_attributes:
                if a.name != paint:
                    layers.setdefault(anchor_name_of_layer(a.name), a.name)
    print(f"  paint layer (COLOR_0): {', '.join(paints) or '-'}")
    print("  colour anchors (glTF frame, weights 0):")
    for name, layer in sorted(layers.items()):
        at = state["anchors"].get(name)
        where = "no white vertex" if at is None else "(" + ", ".join(f"{c:.4f}" for c in at) + ")"
        print(f"    {name} (layer '{layer}', attribute _{layer.upper()}): {where}")
    print("  static anchors (empties):")
    for name, at in state["static_anchors"].items():
        print(f"    {name}: (" + ", ".join(f"{c:.4f}" for c in at) + ")")
    for n in notes:
        print(f"  note: {n}")
    for w in warnings:
        print(f"  WARNING: {w}")


# ---------------------------------------------------------------- add-on
class EXPORT_SCENE_OT_mcl_part(bpy.types.Operator, ExportHelper):
    """Export the selected objects (with their children) as an MCL part"""
    bl_idname = "export_scene.mcl_part"
    bl_label = "Export MCL part"
    bl_options = {"PRESET"}
    filename_ext = ".glb"
    filter_glob: StringProperty(default="*.glb;*.gltf", options={"HIDDEN"})

    def execute(self, context):
        roots = [o for o in context.selected_objects if o.parent not in context.selected_objects]
        if not roots and context.active_object is not None:
            roots = [context.active_object]
        if not roots:
            self.report({"ERROR"}, "Select the object to export")
            return {"CANCELLED"}
        _, warnings = export_part(roots, self.filepath)
        for w in warnings:
            self.report({"WARNING"}, w)
        self.report({"INFO"}, f"Exported {self.filepath}")
        return {"FINISHED"}


def _menu(self, context):
    self.layout.operator(EXPORT_SCENE_OT_mcl_part.bl_idname, text="MCL part (.glb)")


def register():
    bpy.utils.register_class(EXPORT_SCENE_OT_mcl_part)
    bpy.types.TOPBAR_MT_file_export.append(_menu)


def unregister():
    bpy.types.TOPBAR_MT_file_export.remove(_menu)
    bpy.utils.unregister_class(EXPORT_SCENE_OT_mcl_part)


# ---------------------------------------------------------------- command line
def _main(argv):
    if not argv:
        register()  # run from Blender's text editor: adds the menu entry
        return
    out = argv[0]
    if len(argv) > 1:
        obj = bpy.data.objects.get(argv[1])
        if obj is None:
            sys.exit(f"mcl_part_export: no object named '{argv[1]}'; the objects are: "
                     f"{', '.join(sorted(o.name for o in bpy.data.objects))}")
        roots = [obj]
    else:
        sel = [o for o in bpy.context.view_layer.objects if o.select_get()]
        roots = [o for o in sel if o.parent not in sel]
        if not roots and bpy.context.view_layer.objects.active is not None:
            roots = [bpy.context.view_layer.objects.active]
        if not roots:
            sys.exit("mcl_part_export: nothing selected; name the object to export")
    export_part(roots, out)


if __name__ == "__main__":
    _main(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
