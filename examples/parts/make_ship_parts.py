"""The spaceship parts of the example library (examples/spaceship/spaceship.mcl).

make_parts.py imports this file and passes itself in as `kit` (the Part class, the colours and
the geometry functions): make_parts.py is the script Blender runs, so importing it from here would
run it a second time.

The ship is authored like the vehicles (generator frame: +X left, +Y up, +Z front, metres) with
one difference: its parts do not all face the same way. A fin is modelled once, standing up from
its root, and the rules turn it into a wing, a dorsal fin or a ring of tail fins with `rotate`; a
landing-gear leg is modelled once, splaying out towards +X, and the rules turn it outwards at
each mount.

Ground contact: the hull's origin is on the ground below it and its belly is GEAR_H above. The
gear mounts are anchors exactly GEAR_H above the origin and a leg reaches exactly GEAR_H down
from its mount to the bottom of its foot pad. No shape key moves a gear mount or a foot pad up
or down except the leg's own `stowed`, so a landed ship stands on y = 0 whatever the other keys
do (build() checks this for every key before anything is exported).

Materials: every surface gets a material whose name's first dot-separated word is its class —
paint, glass, chrome, rubber, light (emissive), plastic or metal.
"""
import math

import bmesh
from mathutils import Vector

GEAR_H = 1.10   # belly height above the ground = a leg's reach from mount to foot pad bottom
TAIL_R = 0.42   # radius of the tail cone, which no hull key changes (the tail fins ring it)
TAIL_Y = 1.80   # height of the tail cone's axis

# Paint-layer colours of the ship (white and black are the vehicle's primary and secondary).
STRIPE = (0.92, 0.46, 0.08)
METAL = (0.40, 0.41, 0.43)
DARK_METAL = (0.16, 0.16, 0.17)
ENGINE_GLOW = (0.35, 0.75, 1.00)
PLUME = (0.55, 0.85, 1.00)
CANOPY = (0.09, 0.13, 0.18)


def material_names(kit):
    """Colour -> material, for every colour the ship parts paint."""
    return {
        kit.PRIMARY: "paint.hull",
        kit.SECONDARY: "paint.trim",
        STRIPE: "paint.stripe",
        METAL: "metal.hull",
        DARK_METAL: "metal.engine",
        kit.CHROME: "chrome.piston",
        kit.RUBBER: "rubber.foot",
        CANOPY: "glass.canopy",
        ENGINE_GLOW: "light.engine",
        PLUME: "light.plume",
        kit.MARKER: "plastic.marker",
    }


# ---------------------------------------------------------------- hull (origin: on the ground)
def hull_outline(z):
    """Cross-section at station z: (half width, centre height, half height below, above).

    Tail cone (z < -3.1): a circle of TAIL_R; it widens into the body (to z = -1.8), which runs
    straight to z = 1.2, and closes in an ogive nose at z = 4.2. The belly is flat at GEAR_H."""
    kit = _KIT
    if z <= -3.1:
        return TAIL_R, TAIL_Y, TAIL_R, TAIL_R
    if z <= -1.8:
        t = kit.smooth((z + 3.1) / 1.3)
        return (kit.lerp(TAIL_R, 1.15, t), kit.lerp(TAIL_Y, 1.75, t), kit.lerp(TAIL_R, 1.75 - GEAR_H, t),
                kit.lerp(TAIL_R, 0.70, t))
    if z <= 1.2:
        return 1.15, 1.75, 1.75 - GEAR_H, 0.70
    t = min(1.0, (z - 1.2) / 3.0)
    f = math.sqrt(max(0.0, 1 - t * t))
    cy = 1.75 - 0.22 * t * t
    return max(0.03, 1.15 * f), cy, max(0.03, (cy - GEAR_H) * f + 0.02 * t), max(0.03, 0.70 * f)


def hull_v(p):
    """Where p lies between the bottom (-1) and the top (+1) of its section."""
    a, cy, lo, hi = hull_outline(p.z)
    d = p.y - cy
    return max(-1.0, min(1.0, d / (hi if d > 0 else lo)))


def toward_tail(z):
    """1 on the body, falling to 0 on the tail cone: the keys that leave the tail cone alone."""
    return _KIT.smooth((z + 3.2) / 1.0)


def hull_wide(p):
    return Vector((p.x * (1 + 0.25 * toward_tail(p.z)), p.y, p.z))


def hull_tall(p):
    """Raises the top half only: the centre line, everything below it and the belly stay."""
    _, cy, _, _ = hull_outline(p.z)
    return Vector((p.x, p.y + 0.55 * toward_tail(p.z) * max(0.0, p.y - cy), p.z))


def hull_long(p):
    """Stretches the rear half: everything behind z = -2.5 moves back 1.4 m, the front stays."""
    return Vector((p.x, p.y, p.z - 1.4 * _KIT.smooth((-0.5 - p.z) / 2.0)))


def hull_boxy(p):
    """A hauler's square sections: across only (x), so nothing moves up or down. Points on the
    centre line of a section (v = 0) stay, the top and bottom get as wide as the middle."""
    v = abs(hull_v(p))
    n = 5.0
    ellipse = math.sqrt(max(1e-6, 1 - v * v))
    square = max(1e-6, 1 - v ** n) ** (1 / n)
    return Vector((p.x * (1 + (min(1.7, square / ellipse) - 1) * toward_tail(p.z)), p.y, p.z))


def hull_sleek(p):
    """A fighter's dart nose: the nose ahead of z = 1 grows longer and thinner."""
    s = _KIT.smooth((p.z - 1.0) / 3.2)
    return Vector((p.x * (1 - 0.35 * s), p.y, p.z + 1.1 * s))


def ship_hull(kit):
    p = kit.Part("ship_hull")
    zs = kit.stations(-4.0, 4.2, 0.28, dense_end=True, extra=(-3.1, -3.0, -1.8, 1.2))
    rings = []
    n = 32
    for z in zs:
        a, cy, lo, hi = hull_outline(z)
        ring = []
        for i in range(n):
            phi = 2 * math.pi * i / n
            s = math.sin(phi)
            ring.append((a * math.cos(phi), cy + (hi if s > 0 else lo) * s, z))
        rings.append(ring)
    p.loft(rings)

    def colour(c, normal):
        if c.z < -3.05:
            return METAL
        if c.z > 3.85:
            return kit.SECONDARY
        v = hull_v(c)
        if v < -0.45:
            return kit.SECONDARY
        if -1.6 < c.z < 2.6 and -0.16 < v < -0.02:
            return STRIPE
        return kit.PRIMARY
    p.color_fn = colour
    p.details()
    # The tail cap where the main engine mounts, and a dorsal spine of panels.
    p.revolve([(0.0, -4.0), (TAIL_R - 0.02, -4.0), (TAIL_R - 0.02, -4.04), (0.0, -4.04)], segments=24, axis="z",
              center=(0, TAIL_Y, 0), color=DARK_METAL)
    a, cy, lo, hi = hull_outline(-1.0)
    for z in (-1.2, -0.55, 0.1):
        p.box((0, cy + hi - 0.01, z - 0.6), (0.16, 0.08, 0.45), METAL, bevel=0.02)

    body_a, body_cy = hull_outline(0.0)[:2]
    p.anchor("cockpit", (0, body_cy + hull_outline(0.6)[3] - 0.02, 0.6))
    p.anchor("wing_left", (body_a - 0.02, body_cy, -0.2))
    p.anchor("wing_right", (-(body_a - 0.02), body_cy, -0.2))
    engine_z = -2.35
    ea, ecy = hull_outline(engine_z)[:2]
    p.anchor("engine_left", (ea - 0.12, ecy, engine_z))
    p.anchor("engine_right", (-(ea - 0.12), ecy, engine_z))
    p.anchor("engine_center", (0, TAIL_Y, -4.04))
    p.anchor("tail", (0, TAIL_Y, -3.25))
    antenna_z = -1.45
    p.anchor("antenna", (0, hull_outline(antenna_z)[1] + hull_outline(antenna_z)[3] - 0.02, antenna_z))
    p.anchor("gear_front", (0, GEAR_H, 1.0))
    p.anchor("gear_rear_left", (0.55, GEAR_H, -1.6))
    p.anchor("gear_rear_right", (-0.55, GEAR_H, -1.6))
    p.key("long", hull_long)
    p.key("wide", hull_wide)
    p.key("tall", hull_tall)
    p.key("boxy", hull_boxy)
    p.key("sleek", hull_sleek)
    p.ground_anchors = ("gear_front", "gear_rear_left", "gear_rear_right")
    return p


# ---------------------------------------------------------------- canopy (origin: bottom centre)
def ship_canopy(kit):
    """A glass bubble on a dark frame; its base reaches 12 cm down into the hull's curved top."""
    p = kit.Part("ship_canopy")
    rings = []
    for z in kit.stations(-1.0, 1.1, 0.1, dense_end=True):
        t = (z - 0.05) / 1.05
        f = math.sqrt(max(0.0, 1 - t * t)) if abs(t) < 1 else 0.0
        w = max(0.02, 0.46 * f ** 0.8)
        h = max(0.01, 0.48 * f ** 0.6 * (1 - 0.25 * max(0.0, t)))
        ring = [(w * math.cos(math.pi * i / 14), h * math.sin(math.pi * i / 14), z) for i in range(15)]
        ring += [(-w, -0.12, z), (w, -0.12, z)]
        rings.append(ring)
    p.loft(rings)
    p.color_fn = lambda c, n: CANOPY if c.y > 0.07 and abs(c.x) > 0.03 else kit.SECONDARY
    p.key("tall", lambda q: Vector((q.x, q.y * 1.35 if q.y > 0 else q.y, q.z)))
    p.key("long", lambda q: Vector((q.x, q.y, q.z * 1.3)))
    return p


# ---------------------------------------------------------------- fin (origin: root leading edge)
FIN_SPAN = 1.9


def fin_leading_edge(y):
    return 0.4 - 0.75 * max(0.0, y / FIN_SPAN)


def fin_chord(y):
    return _KIT.lerp(1.45, 0.45, max(0.0, y / FIN_SPAN))


def ship_fin(kit):
    """A tapered, swept fin standing up (+Y) from its root, leading edge forward (+Z). The root
    starts 0.15 m below the origin so that it reaches into whatever it is mounted on; the rules
    turn the fin into wings, dorsal and tail fins with `rotate`."""
    p = kit.Part("ship_fin")
    rings = []
    for i in range(13):
        y = kit.lerp(-0.15, FIN_SPAN, i / 12)
        leading, chord = fin_leading_edge(y), fin_chord(y)
        thick = kit.lerp(0.13, 0.04, max(0.0, y / FIN_SPAN))
        rings.append([(0.0, y, leading), (thick * 0.5, y, leading - 0.2 * chord),
                      (thick * 0.35, y, leading - 0.6 * chord), (0.004, y, leading - chord),
                      (-thick * 0.35, y, leading - 0.6 * chord), (-thick * 0.5, y, leading - 0.2 * chord)])
    p.loft(rings)

    def colour(c, n):
        if c.y > 0.78 * FIN_SPAN:
            return kit.SECONDARY  # the tip
        if c.z > fin_leading_edge(c.y) - 0.15 * fin_chord(c.y):
            return STRIPE  # the leading edge
        return kit.PRIMARY
    p.color_fn = colour
    p.key("tall", lambda q: Vector((q.x, q.y + 0.9 * kit.clamp(q.y / FIN_SPAN), q.z)))
    p.key("long", lambda q: Vector((q.x, q.y, q.z * 1.35)))
    p.key("swept", lambda q: Vector((q.x, q.y, q.z - 0.9 * kit.clamp(q.y / FIN_SPAN))))
    p.key("wide", lambda q: Vector((q.x * 1.8, q.y, q.z)))
    return p


# ---------------------------------------------------------------- engine (origin: front centre)
ENGINE_R = 0.38


def ship_engine(kit):
    """A thruster nacelle pointing back (-Z) from its mounting face; `nozzle` is the centre of
    the exhaust, where a plume attaches."""
    p = kit.Part("ship_engine")
    r = ENGINE_R
    p.revolve([(0.0, 0.10), (r - 0.08, 0.10), (r, 0.0), (r, -1.25), (r - 0.08, -1.30), (0.0, -1.30)],
              segments=28, axis="z", color=kit.PRIMARY)
    p.details()
    p.revolve([(r - 0.08, -1.22), (r - 0.02, -1.30), (r + 0.05, -1.72), (r + 0.01, -1.74), (r - 0.08, -1.42),
               (r - 0.08, -1.22)], segments=28, axis="z", color=DARK_METAL)
    p.revolve([(0.0, -1.40), (r - 0.07, -1.40), (r - 0.07, -1.43), (0.0, -1.43)], segments=28, axis="z",
              color=ENGINE_GLOW)
    for z in (-0.35, -0.95):  # bands
        p.revolve([(r - 0.01, z), (r + 0.012, z - 0.02), (r + 0.012, z - 0.12), (r - 0.01, z - 0.14), (r - 0.01, z)],
                  segments=28, axis="z", color=kit.SECONDARY)
    p.anchor("nozzle", (0, 0, -1.60))
    p.key("long", lambda q: Vector((q.x, q.y, q.z - 0.7 * kit.smooth((-0.15 - q.z) / 0.9))))
    p.key("wide", lambda q: Vector((q.x * 1.3, q.y * 1.3, q.z)))
    return p


def ship_plume(kit):
    """The exhaust of a flying ship: a glowing cone from the nozzle backwards."""
    p = kit.Part("ship_plume")
    p.revolve([(0.0, 0.05), (ENGINE_R - 0.08, 0.05), (ENGINE_R - 0.10, -0.4), (0.22, -1.0), (0.10, -1.7), (0.0, -2.0)],
              segments=24, axis="z", color=PLUME)
    p.key("long", lambda q: Vector((q.x, q.y, q.z * 1.6 if q.z < 0 else q.z)))
    p.key("wide", lambda q: Vector((q.x * 1.3, q.y * 1.3, q.z)))
    return p


# ---------------------------------------------------------------- antenna (origin: foot of the mast)
def ship_antenna(kit):
    """A mast with a dish and a light at the top, standing up from its foot; the rules rake it
    back with `rotate`."""
    p = kit.Part("ship_antenna")
    p.box((0, 0.04, 0), (0.22, 0.10, 0.30), DARK_METAL, bevel=0.03)
    beam(kit, p, (0, -0.05, 0), (0, 1.0, 0), 0.05, METAL)
    p.revolve([(0.0, 0.0), (0.18, 0.07), (0.19, 0.085), (0.03, 0.035), (0.0, 0.035)], segments=20, axis="z",
              center=(0, 0.82, -0.02), color=kit.PRIMARY)  # the dish, facing forward
    p.revolve([(0.0, -0.04), (0.035, -0.02), (0.035, 0.02), (0.0, 0.04)], segments=12, axis="y",
              center=(0, 1.02, 0), color=ENGINE_GLOW)
    p.key("tall", lambda q: Vector((q.x, q.y + 0.5 * kit.clamp(q.y / 1.0), q.z)))   # a longer mast
    p.key("long", lambda q: Vector((q.x * (1 + 0.4 * kit.clamp((q.y - 0.6) / 0.1)), q.y, q.z)))  # a wider dish
    return p


# ---------------------------------------------------------------- landing gear (origin: mount)
FOOT_OUT = 0.35  # the foot stands this far out (+X) from the mount


def beam(kit, part, a, b, thickness, color):
    """A square beam from point a to point b (a separate closed piece)."""
    a, b = Vector(a), Vector(b)
    tmp = bmesh.new()
    bmesh.ops.create_cube(tmp, size=1.0)
    axis = b - a
    basis = axis.to_track_quat('Y', 'Z').to_matrix()
    for v in tmp.verts:
        local = Vector((v.co.x * thickness, (v.co.y + 0.5) * axis.length, v.co.z * thickness))
        v.co = a + basis @ local
    bmesh.ops.bevel(tmp, geom=list(tmp.edges), offset=thickness * 0.2, segments=1, affect='EDGES', clamp_overlap=True)
    part.merge(tmp, color)


def gear_keys(kit, p):
    h = GEAR_H
    down = lambda q: kit.clamp(-q.y / h)  # 0 at the mount, 1 at the foot
    # Retracted: the foot rises to just under the belly, the strut folds.
    p.key("stowed", lambda q: q + Vector((-0.6 * FOOT_OUT * kit.smooth(down(q)), 0.78 * h * kit.smooth(down(q)), 0)))
    # The remaining keys move nothing up or down, so a landed foot stays on the ground.
    p.key("wide", lambda q: Vector((q.x + 0.30 * kit.smooth(down(q)), q.y, q.z)))    # wider stance
    p.key("long", lambda q: Vector((q.x, q.y, q.z * (1 + 0.6 * down(q)))))           # longer skid
    p.key("boxy", lambda q: Vector((q.x, q.y, q.z * 1.5)))                              # chunkier


def ship_gear(kit, name, thickness, pad_r):
    """A landing leg splaying out towards +X: mount block, strut, piston, foot pad whose bottom,
    the anchor `foot`, is GEAR_H below the mount."""
    p = kit.Part(name)
    h = GEAR_H
    pad_h = 0.09
    foot = Vector((FOOT_OUT, -h, 0.0))
    knee = Vector((0.20, -0.50 * h, 0.0))
    p.box((0, 0.05, 0), (0.30, 0.22, 0.34), DARK_METAL, bevel=0.03)
    beam(kit, p, (0.0, 0.05, 0.0), knee, thickness, kit.PRIMARY)
    beam(kit, p, knee + Vector((0, 0.08, 0)), foot + Vector((0, pad_h, 0)), thickness * 0.6, kit.CHROME)
    if thickness > 0.15:  # the heavy leg has a brace
        beam(kit, p, (0.0, 0.02, 0.12), knee + Vector((0, 0, -0.03)), thickness * 0.5, DARK_METAL)
        beam(kit, p, (0.0, 0.02, -0.12), knee + Vector((0, 0, 0.03)), thickness * 0.5, DARK_METAL)
    p.revolve([(0.0, pad_h + 0.06), (thickness * 0.7, pad_h + 0.06), (pad_r * 0.7, pad_h), (pad_r, pad_h * 0.55),
               (pad_r, 0.0), (0.0, 0.0)], segments=24, axis="y", center=tuple(foot), color=kit.RUBBER)
    p.anchor("foot", tuple(foot), on_ground=True)
    gear_keys(kit, p)
    p.ground_anchors = ("foot",)
    return p


# ---------------------------------------------------------------- all ship parts
_KIT = None


def ship_parts(kit):
    global _KIT
    _KIT = kit
    parts = [ship_hull(kit), ship_canopy(kit), ship_fin(kit), ship_engine(kit), ship_plume(kit),
             ship_antenna(kit), ship_gear(kit, "ship_gear_strut", 0.11, 0.22),
             ship_gear(kit, "ship_gear_heavy", 0.19, 0.30)]
    materials = material_names(kit)
    for part in parts:
        part.materials = materials
        check_ground_anchors(part)
        yield part


def check_ground_anchors(part):
    """The ground contact holds by construction: no key but `stowed` moves a ground anchor in y."""
    for name in getattr(part, "ground_anchors", ()):
        pos = dict(part.anchors)[name]
        for key, fn in part.keys:
            if key != "stowed" and abs(fn(pos + part.offset).y - (pos + part.offset).y) > 1e-6:
                raise SystemExit(f"make_ship_parts: key '{key}' of {part.name} moves the ground anchor '{name}' "
                                 f"up or down")
