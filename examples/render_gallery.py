"""Renders generated vehicles (.glb files written by mcl-gen) to PNG images for docs/gallery.md.

Run headless (scripts/make-gallery.sh does this):
    blender -b --factory-startup -P examples/render_gallery.py -- <image folder> <a.glb> [<b.glb> ...]
    blender -b --factory-startup -P examples/render_gallery.py -- --lod-row <image.png> <levels.glb>
    blender -b --factory-startup -P examples/render_gallery.py -- --row <image.png> <a.glb> <b.glb> ...
    blender -b --factory-startup -P examples/render_gallery.py -- --collage <image folder> <a.png> ...

Writes one image per file (same base name, .png) and `collage.png`, those images tiled on one
grid; three-quarter view from the front left. The renderer is Cycles on the CPU, so that the
materials mcl-gen writes show as they would in any PBR viewer: the paint's clearcoat, see-through
glass, mirroring chrome, matt rubber and glowing lights. The studio is a grey ground plane that
catches the shadows, a sky that is light above and darker below the horizon (what chrome and the
clearcoat reflect), a soft key sun from the front left and a weaker fill from the right; suns
light a car and a spaceship alike, whatever their size. The vehicles are imported exactly as
mcl-gen wrote them; nothing is moved apart from placing each one at its place in a row.

With --lod-row, <levels.glb> holds levels of detail as sibling nodes (mcl-gen --lod-form nodes:
ROOT_LOD0, ROOT_LOD1, … under ROOT), and the image shows them side by side, LOD 0 on the left.
With --row, every file is one vehicle of the row, in the order given (the gallery's wear row).

MCL_GALLERY_SAMPLES sets the samples per pixel: by default 24 with Blender's denoiser when the
build has OpenImageDenoise, and 32 without one (Debian's Blender 3.4 has none), which leaves a
fine grain in the paint; more samples smooth it at the cost of time (about a minute a vehicle at
32 on two busy cores).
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

try:
    import _cycles
    HAVE_DENOISER = bool(getattr(_cycles, "with_openimagedenoise", False))
except ImportError:
    HAVE_DENOISER = False

IMAGE_SIZE = (640, 400)
COLLAGE_COLUMNS = 4
SAMPLES = int(os.environ.get("MCL_GALLERY_SAMPLES", "24" if HAVE_DENOISER else "32"))


def reset_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.engine = 'CYCLES'
    cycles = scene.cycles
    cycles.device = 'CPU'
    cycles.samples = SAMPLES
    cycles.use_adaptive_sampling = True
    cycles.adaptive_threshold = 0.04
    cycles.use_denoising = HAVE_DENOISER
    if HAVE_DENOISER:
        cycles.denoiser = 'OPENIMAGEDENOISE'
    # Few bounces: enough for glass in front of paint and chrome reflecting the body.
    cycles.max_bounces = 6
    cycles.diffuse_bounces = 2
    cycles.glossy_bounces = 3
    cycles.transparent_max_bounces = 8
    cycles.transmission_bounces = 4
    cycles.caustics_reflective = cycles.caustics_refractive = False
    cycles.blur_glossy = 1.0  # softens the fireflies of small bright highlights
    cycles.sample_clamp_indirect = 4.0
    # Two threads at most: the gallery is rebuilt on shared machines too.
    scene.render.threads_mode = 'FIXED'
    scene.render.threads = min(2, os.cpu_count() or 1)
    scene.render.film_transparent = False
    scene.render.image_settings.file_format = 'PNG'
    scene.render.image_settings.color_mode = 'RGB'
    scene.render.image_settings.compression = 90
    scene.view_settings.view_transform = 'Filmic'
    scene.view_settings.look = 'Medium High Contrast'
    scene.view_settings.exposure = 0.0
    add_studio(scene)
    return scene


def add_studio(scene):
    """The sky (the world) and the two suns; the ground comes with add_ground, under the vehicles."""
    world = bpy.data.worlds.new("studio sky")
    world.use_nodes = True
    nodes, links = world.node_tree.nodes, world.node_tree.links
    background = nodes["Background"]
    coordinates = nodes.new("ShaderNodeTexCoord")
    separate = nodes.new("ShaderNodeSeparateXYZ")
    ramp = nodes.new("ShaderNodeValToRGB")
    # The direction's height: the ground side a warm dark grey, the horizon bright, the zenith a
    # pale blue, so chrome shows a horizon line and the paint a light top edge.
    stops = ramp.color_ramp.elements
    stops[0].position, stops[0].color = 0.40, (0.10, 0.095, 0.09, 1.0)
    stops[1].position, stops[1].color = 0.52, (0.95, 0.95, 0.95, 1.0)
    top = stops.new(1.0)
    top.color = (0.55, 0.65, 0.80, 1.0)
    to_unit = nodes.new("ShaderNodeMapRange")  # z in [-1, 1] -> [0, 1]
    to_unit.inputs["From Min"].default_value = -1.0
    links.new(coordinates.outputs["Generated"], separate.inputs["Vector"])
    links.new(separate.outputs["Z"], to_unit.inputs["Value"])
    links.new(to_unit.outputs["Result"], ramp.inputs["Fac"])
    links.new(ramp.outputs["Color"], background.inputs["Color"])
    background.inputs["Strength"].default_value = 0.9
    scene.world = world

    def sun(name, strength, rotation_degrees, angle_degrees, shadows):
        light = bpy.data.lights.new(name, 'SUN')
        light.energy = strength
        light.angle = math.radians(angle_degrees)
        light.cycles.cast_shadow = shadows
        obj = bpy.data.objects.new(name, light)
        obj.rotation_euler = [math.radians(a) for a in rotation_degrees]
        scene.collection.objects.link(obj)

    # Key from the camera's side (front left, high), fill from the right, without its own shadow.
    sun("key", 3.2, (40.0, 0.0, -35.0), 8.0, True)
    sun("fill", 0.8, (60.0, 0.0, 110.0), 20.0, False)


def import_vehicle(path):
    """Imports one .glb; returns its root objects and its mesh objects. The importer makes a
    Principled BSDF of every material and multiplies the vertex colours (the paint) in."""
    before = set(bpy.data.objects)
    bpy.ops.import_scene.gltf(filepath=path)
    new = set(bpy.data.objects) - before
    meshes = [o for o in new if o.type == 'MESH']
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
    material = bpy.data.materials.new("studio floor")
    material.use_nodes = True
    shader = material.node_tree.nodes["Principled BSDF"]
    shader.inputs["Base Color"].default_value = (0.50, 0.50, 0.52, 1.0)
    shader.inputs["Roughness"].default_value = 0.85
    shader.inputs["Specular"].default_value = 0.2
    ground.data.materials.append(material)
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


def aim_orthographic(scene, corners, size, direction=(0.6, -1.0, 0.85)):
    """An orthographic camera that fits every point of `corners` into an image of `size`."""
    cam = bpy.data.objects.new("row camera", bpy.data.cameras.new("row camera"))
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
    scene.render.engine = 'CYCLES'  # the glTF importer switches to Eevee
    scene.render.resolution_x, scene.render.resolution_y = size
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)


ROW_SIZE = (1200, 340)
ROW_DIRECTION = Vector((0.6, -1.0, 0.55))


def render_lod_row(image, path):
    """The levels of detail of one file (sibling NAME_LODn nodes), LOD 0 on the left."""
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
    lod0 = [m for m in meshes if levels[0] in _ancestors(m)]
    groups = [[level] for level in levels]
    # The step between levels is LOD 0's size, not that of all levels on top of each other.
    render_row_of(scene, image, groups, meshes, lod0)


def render_file_row(image, paths):
    """One vehicle per file, in the order given."""
    scene = reset_scene()
    groups, meshes, first = [], [], None
    for path in paths:
        roots, file_meshes = import_vehicle(path)
        groups.append(roots)
        meshes += file_meshes
        first = first or file_meshes
    render_row_of(scene, image, groups, meshes, first)


def _ancestors(obj):
    while obj is not None:
        yield obj
        obj = obj.parent


def render_row_of(scene, image, groups, meshes, one_vehicle):
    across = Vector((-ROW_DIRECTION.y, ROW_DIRECTION.x, 0.0)).normalized()  # left to right on the ground
    lo, hi = bounds(one_vehicle)
    step = max(hi.x - lo.x, hi.y - lo.y) * 0.82
    for k, group in enumerate(groups):
        for obj in group:
            obj.location += across * (k * step)
    bpy.context.view_layer.update()
    lo, hi = bounds(meshes)
    add_ground(scene, 400.0, (lo + hi) / 2)
    # Fitted to each part's box, not to the box around all of them, which the diagonal row would
    # leave mostly empty.
    corners = [obj.matrix_world @ Vector(c) for obj in meshes for c in obj.bound_box]
    aim_orthographic(scene, corners, ROW_SIZE, ROW_DIRECTION)
    render(scene, image, ROW_SIZE)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) == 3 and argv[0] == "--lod-row":
        render_lod_row(argv[1], argv[2])
        return
    if len(argv) >= 3 and argv[0] == "--collage":  # only the collage, from images already rendered
        write_collage(argv[1], argv[2:])
        return
    if len(argv) >= 3 and argv[0] == "--row":
        render_file_row(argv[1], argv[2:])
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

    write_collage(folder, [os.path.join(folder, os.path.splitext(os.path.basename(p))[0] + ".png") for p in files])


COLLAGE_TILE = (320, 200)


def write_collage(folder, images):
    """collage.png: the vehicles' images on a grid, COLLAGE_COLUMNS across, each scaled down to
    COLLAGE_TILE. Tiled rather than rendered as one scene, which cost Cycles six images' time."""
    import numpy
    columns = min(COLLAGE_COLUMNS, len(images))
    rows = (len(images) + columns - 1) // columns
    width, height = COLLAGE_TILE
    canvas = numpy.ones((rows * height, columns * width, 4), dtype=numpy.float32)
    canvas[:, :, :3] = 0.93  # the empty cells of the last row
    for i, path in enumerate(images):
        image = bpy.data.images.load(path)
        image.scale(width, height)
        pixels = numpy.empty(width * height * 4, dtype=numpy.float32)
        image.pixels.foreach_get(pixels)
        row, column = divmod(i, columns)
        top = (rows - 1 - row) * height  # Blender's pixel rows run bottom to top
        canvas[top:top + height, column * width:(column + 1) * width] = pixels.reshape(height, width, 4)
        bpy.data.images.remove(image)
    collage = bpy.data.images.new("collage", columns * width, rows * height)
    collage.pixels.foreach_set(canvas.ravel())
    collage.filepath_raw = os.path.join(folder, "collage.png")
    collage.file_format = 'PNG'
    collage.save()


main()
