"""Renders generated vehicles (.glb files written by mcl-gen) to PNG images for docs/gallery.md.

Run headless (scripts/make-gallery.sh does this):
    blender -b --factory-startup -P examples/render_gallery.py -- <image folder> <a.glb> [<b.glb> ...]
    blender -b --factory-startup -P examples/render_gallery.py -- --lod-row <image.png> <levels.glb>

Writes one image per file (same base name, .png) and `collage.png` with every vehicle on one
grid, three-quarter view from the front left, with Blender's Workbench renderer (no GPU needed).
The vehicles are imported exactly as mcl-gen wrote them; nothing is moved apart from placing
each one on its own grid cell for the collage.

With --lod-row, <levels.glb> holds levels of detail as sibling nodes (mcl-gen --lod-form nodes:
ROOT_LOD0, ROOT_LOD1, … under ROOT), and the image shows them side by side, LOD 0 on the left.
"""
import math
import os
import re
import sys

import bpy
from mathutils import Vector

try:  # Blender 3.4's glTF importer still uses np.bool, which NumPy 1.24 (Debian 12) removed.
    import numpy
    if not hasattr(numpy, "bool"):
        numpy.bool = bool
except ImportError:
    pass  # the importer reports that NumPy is missing

IMAGE_SIZE = (640, 400)
COLLAGE_COLUMNS = 4
GAP = (2.4, 5.0)  # metres between vehicles on the collage: across, and front to back


def reset_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.engine = 'BLENDER_WORKBENCH'
    shading = scene.display.shading
    shading.light = 'STUDIO'
    shading.color_type = 'VERTEX'
    shading.show_shadows = True
    shading.shadow_intensity = 0.45
    shading.show_cavity = True
    shading.cavity_type = 'WORLD'
    shading.background_type = 'VIEWPORT'
    shading.background_color = (0.93, 0.94, 0.96)
    scene.display.light_direction = (0.45, -0.35, 0.85)
    scene.world = bpy.data.worlds.new("background")
    scene.world.color = (0.90, 0.91, 0.93)  # Workbench renders the world colour behind everything
    scene.render.film_transparent = False
    scene.render.image_settings.file_format = 'PNG'
    scene.render.image_settings.color_mode = 'RGB'
    scene.render.image_settings.compression = 90
    scene.view_settings.view_transform = 'Standard'
    return scene


def import_vehicle(path):
    """Imports one .glb; returns its mesh objects. Colour attributes become the active colours
    so that Workbench shows the paint mcl-gen baked into the vertices."""
    before = set(bpy.data.objects)
    bpy.ops.import_scene.gltf(filepath=path)
    new = set(bpy.data.objects) - before
    meshes = [o for o in new if o.type == 'MESH']
    for obj in meshes:
        attrs = obj.data.color_attributes
        if len(attrs):
            attrs.active_color = attrs[0]
    return [o for o in new if o.parent is None], meshes


def bounds(objects):
    lo = Vector((math.inf,) * 3)
    hi = Vector((-math.inf,) * 3)
    for obj in objects:
        for corner in obj.bound_box:
            p = obj.matrix_world @ Vector(corner)
            lo = Vector(map(min, lo, p))
            hi = Vector(map(max, hi, p))
    return lo, hi


def add_ground(scene, size, centre):
    bpy.ops.mesh.primitive_plane_add(size=size, location=(centre.x, centre.y, 0.0))
    ground = bpy.context.active_object
    ground.data.color_attributes.new("Col", 'BYTE_COLOR', 'CORNER')
    for item in ground.data.color_attributes["Col"].data:
        item.color = (0.92, 0.92, 0.93, 1.0)
    return ground


def aim_camera(scene, lo, hi, lens=50.0, direction=(0.95, -1.0, 0.42)):
    """Three-quarter view from the vehicle's front left (glTF +Z front is Blender -Y)."""
    cam = scene.camera
    if cam is None:
        cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
        scene.collection.objects.link(cam)
        scene.camera = cam
    cam.data.lens = lens
    centre = (lo + hi) / 2
    radius = max((hi - lo).length / 2, 1.0)
    direction = Vector(direction).normalized()
    distance = radius / math.tan(math.atan(18.0 / lens)) * 1.08
    cam.location = centre + direction * distance
    cam.rotation_euler = (centre - cam.location).to_track_quat('-Z', 'Y').to_euler()
    cam.data.clip_end = distance * 4


def box_corners(lo, hi):
    return [Vector((x, y, z)) for x in (lo.x, hi.x) for y in (lo.y, hi.y) for z in (lo.z, hi.z)]


def aim_orthographic(scene, corners, size, direction=(0.6, -1.0, 0.85)):
    """An orthographic camera that fits every point of `corners` into an image of `size`."""
    cam = bpy.data.objects.new("collage camera", bpy.data.cameras.new("collage camera"))
    scene.collection.objects.link(cam)
    scene.camera = cam
    cam.data.type = 'ORTHO'
    view = -Vector(direction).normalized()
    rotation = view.to_track_quat('-Z', 'Y')
    right, up = rotation @ Vector((1, 0, 0)), rotation @ Vector((0, 1, 0))
    lo, hi = Vector(map(min, *corners)), Vector(map(max, *corners))
    xs, ys = [c.dot(right) for c in corners], [c.dot(up) for c in corners]
    aspect = size[0] / size[1]
    cam.data.ortho_scale = max(max(xs) - min(xs), (max(ys) - min(ys)) * aspect) * 1.06
    centre = right * (max(xs) + min(xs)) / 2 + up * (max(ys) + min(ys)) / 2
    depth = (hi - lo).length
    cam.location = centre + ((lo + hi) / 2).dot(view) * view - view * depth
    cam.rotation_euler = rotation.to_euler()
    cam.data.clip_end = depth * 3


def render(scene, path, size):
    scene.render.engine = 'BLENDER_WORKBENCH'  # the glTF importer switches to Eevee
    scene.render.resolution_x, scene.render.resolution_y = size
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)


LOD_ROW_SIZE = (1200, 340)


def render_lod_row(image, path):
    """The levels of one vehicle next to each other across the picture, seen from the gallery's angle."""
    scene = reset_scene()
    before = set(bpy.data.objects)
    _, meshes = import_vehicle(path)
    level_of = {}
    for obj in set(bpy.data.objects) - before:
        match = re.search(r"_LOD(\d+)$", obj.name)
        if match:
            level_of[obj] = int(match.group(1))
    levels = sorted(level_of, key=level_of.get)
    if len(levels) < 2:
        sys.exit("render_gallery.py: %s has no sibling levels of detail (mcl-gen --lod N --lod-form nodes)" % path)
    direction = Vector((0.6, -1.0, 0.55))
    across = Vector((-direction.y, direction.x, 0.0)).normalized()  # the picture's left-to-right on the ground
    lo, hi = bounds(meshes)
    step = max(hi.x - lo.x, hi.y - lo.y) * 0.82
    for k, level in enumerate(levels):
        level.location += across * (k * step)
    bpy.context.view_layer.update()
    lo, hi = bounds(meshes)
    add_ground(scene, 400.0, (lo + hi) / 2)
    # Fitted to each part's box, not to the box around all three, which the diagonal row would
    # leave mostly empty.
    corners = [obj.matrix_world @ Vector(c) for obj in meshes for c in obj.bound_box]
    aim_orthographic(scene, corners, LOD_ROW_SIZE, direction)
    render(scene, image, LOD_ROW_SIZE)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) == 3 and argv[0] == "--lod-row":
        render_lod_row(argv[1], argv[2])
        return
    if len(argv) < 2:
        sys.exit("usage: render_gallery.py -- <image folder> <vehicle.glb>...")
    folder, files = argv[0], argv[1:]
    os.makedirs(folder, exist_ok=True)

    for path in files:
        scene = reset_scene()
        _, meshes = import_vehicle(path)
        lo, hi = bounds(meshes)
        add_ground(scene, 400.0, (lo + hi) / 2)
        aim_camera(scene, lo, hi)
        name = os.path.splitext(os.path.basename(path))[0]
        render(scene, os.path.join(folder, name + ".png"), IMAGE_SIZE)

    # The collage: the vehicles in rows, seen from the same angle. Each takes as much room as it
    # needs across (a spaceship with its wings is three cars wide), each row as much as its
    # longest vehicle front to back.
    scene = reset_scene()
    everything = []
    across, row_start, row_length = 0.0, 0.0, 0.0
    for i, path in enumerate(files):
        if i and i % COLLAGE_COLUMNS == 0:
            across, row_start, row_length = 0.0, row_start + row_length + GAP[1], 0.0
        roots, meshes = import_vehicle(path)
        lo, hi = bounds(meshes)
        offset = Vector((across - lo.x, row_start - lo.y, 0.0))
        for obj in roots:
            obj.location += offset
        bpy.context.view_layer.update()
        across += hi.x - lo.x + GAP[0]
        row_length = max(row_length, hi.y - lo.y)
        everything += meshes
    lo, hi = bounds(everything)
    add_ground(scene, 400.0, (lo + hi) / 2)
    aim_orthographic(scene, box_corners(lo, hi), (1600, 1000))
    render(scene, os.path.join(folder, "collage.png"), (1600, 1000))


main()
