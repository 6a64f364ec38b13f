"""A Blender cloth scene from `mannequin animate`'s .glb (docs/cloth.md).

    blender -b --python scripts/blender/mannequin_scene.py -- OUT/animation.glb [options]

Imports the glb (either layout), sets the scene's rate and frame range to the motion's own (read
from the glb's scene extras, which `animate` writes), makes every mesh (parts and patches) a
collision object, optionally adds a garment with a cloth modifier (an OBJ, or a generated tube
around the torso or a sheet above the head for smoke tests), simulates frame by frame, writes the
garment's positions per frame as a PC2 point cache and the .blend, and prints one JSON line.

Axes: Blender is +Z up; the glTF importer maps glTF (X, Y, Z) to Blender (X, -Z, Y), so Blender
world = (y, -x, z) of the scan axes (SPEC 2). The PC2 cache and the garment OBJ written here are
in Blender world axes, metres (`mannequin clearance --axes blender`). Frame f of the scene is
data frame first_frame + f (the importer puts time t at frame t * fps); the cache's start frame
is the data frame of its first sample.
"""

import argparse
import json
import math
import os
import struct
import sys
import time

import bpy
import mathutils
from mathutils.bvhtree import BVHTree

try:  # Debian's numpy dropped numpy.bool, which Blender 3.4's glTF importer still uses.
    import numpy

    if not hasattr(numpy, "bool"):
        numpy.bool = bool
except ImportError:
    pass


def parse_args(argv):
    parser = argparse.ArgumentParser(prog="mannequin_scene.py", description=__doc__.split("\n")[0])
    parser.add_argument("glb", help="animation .glb written by `mannequin animate`")
    parser.add_argument("--out", help="the .blend to write (default: beside the glb)")
    parser.add_argument("--garment", help="garment OBJ (triangles or quads; its vertex order is "
                        "kept, so the cache's points are the OBJ's vertices)")
    parser.add_argument("--garment-axes", choices=["gltf", "blender", "scan"], default="gltf",
                        help="axes of the garment OBJ (default gltf: +Y up, as the glb)")
    parser.add_argument("--generate", choices=["none", "tube", "sheet"], default="none",
                        help="a generated garment instead of --garment: a tube around the torso "
                        "or a square sheet 3 cm above the head")
    parser.add_argument("--tube-margin", type=float, default=0.01,
                        help="generated tube's distance outside the torso's skin, m; rings "
                        "closer than this to another part are dropped")
    parser.add_argument("--sheet-size", type=float, default=0.9, help="sheet side, m")
    parser.add_argument("--sheet-vertices", type=int, default=65, help="sheet vertices per side")
    parser.add_argument("--pc2", help="garment cache to write (default: GARMENT.pc2 beside --out)")
    parser.add_argument("--garment-out", help="garment rest mesh OBJ to write, Blender axes "
                        "(default: beside the cache)")
    parser.add_argument("--frames", help="A:B scene frames to simulate (default: the motion's)")
    parser.add_argument("--thickness", type=float, default=0.005,
                        help="collision outer thickness of every body part, m")
    parser.add_argument("--thickness-inner", type=float, default=0.02,
                        help="collision inner thickness, m (Blender uses it for soft bodies only)")
    parser.add_argument("--culling", choices=["on", "off"], default="on",
                        help="on (Blender's default): collide against the front faces only, so a "
                        "vertex that got in is pushed out along the outward normals; off: both "
                        "sides, which also holds a vertex that got in inside")
    parser.add_argument("--normal-impulses", choices=["on", "off"], default="off",
                        help="collision impulses along the collider's normals")
    parser.add_argument("--friction", type=float, default=5.0, help="collision friction (0-80)")
    parser.add_argument("--time-scale", default="real",
                        help="cloth speed multiplier: real (default) = sqrt(1000) / rate, so that "
                        "the cloth falls at 9.81 m/s^2 at the motion's rate (Blender's cloth "
                        "counts time in frames with gravity scaled by 0.001, i.e. 31.6 frames a "
                        "second, whatever the scene's rate: at 120 Hz its own 1.0 runs the cloth "
                        "3.8 times too fast), or a number (Blender's Speed Multiplier)")
    parser.add_argument("--quality", type=int, default=5, help="cloth substeps per frame")
    parser.add_argument("--collision-quality", type=int, default=3,
                        help="collision iterations per substep")
    parser.add_argument("--cloth-distance", type=float, default=0.005,
                        help="cloth's own minimum distance to colliders, m")
    parser.add_argument("--lowest-sole", action="store_true",
                        help="also report the lowest foot vertex (Blender z) over the frames")
    return parser.parse_args(argv)


def read_glb_extras(path):
    """The scene's extras {"mannequin": {...}} from the glb's JSON chunk (no importer needed)."""
    with open(path, "rb") as f:
        header = f.read(12)
        if len(header) != 12 or header[:4] != b"glTF":
            raise SystemExit(f"{path}: not a binary glTF (.glb)")
        length, kind = struct.unpack("<II", f.read(8))
        if kind != 0x4E4F534A:
            raise SystemExit(f"{path}: the first chunk is not JSON")
        document = json.loads(f.read(length))
    scenes = document.get("scenes", [])
    extras = scenes[document.get("scene", 0)].get("extras", {}) if scenes else {}
    motion = extras.get("mannequin")
    if motion is None:
        raise SystemExit(f"{path}: no mannequin extras (rate, frames): write it with a current "
                         "`mannequin animate`")
    return motion


def set_scene_rate(scene, motion, frames):
    rate = float(motion["rate_hz"])
    # Blender's rate is fps / fps_base; its glTF importer puts keyframes at t * fps, so fps is
    # the rounded rate and fps_base corrects playback (exact for integer rates).
    scene.render.fps = max(1, round(rate))
    scene.render.fps_base = scene.render.fps / rate
    count = (int(motion["last_frame"]) - int(motion["first_frame"])) + 1
    begin, end = 0, count - 1
    if frames:
        a, b = frames.split(":")
        begin = int(a) if a else 0
        end = (int(b) - 1) if b else count - 1
        if not (0 <= begin <= end < count):
            raise SystemExit(f"--frames {frames}: the motion has scene frames 0..{count - 1}")
    scene.frame_start, scene.frame_end = begin, end
    return begin, end


def cloth_time_scale(option, rate):
    """Blender's cloth speed multiplier for a scene at `rate` frames a second.

    Blender's cloth solver counts time in frames and scales gravity by 0.001, so with speed 1 a
    free fall covers 0.5 * 0.00981 m * frames^2: real gravity at sqrt(1000) = 31.6 frames a
    second, whatever the scene's rate (its soft-body manual: "at 25 fps set Speed to 1.3").
    At the motion's rate the cloth keeps real time with sqrt(1000) / rate.
    """
    if option == "real":
        return math.sqrt(1000.0) / rate
    try:
        value = float(option)
    except ValueError:
        raise SystemExit(f"--time-scale {option}: expected real or a number")
    if value <= 0:
        raise SystemExit(f"--time-scale {option}: expected a positive number")
    return value


def clear_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def import_glb(path):
    before = set(bpy.data.objects)
    bpy.ops.import_scene.gltf(filepath=path)
    return [o for o in bpy.data.objects if o not in before]


def make_colliders(objects, args):
    colliders = []
    for obj in objects:
        if obj.type != "MESH":
            continue
        obj.modifiers.new(name="Collision", type="COLLISION")
        settings = obj.collision
        settings.thickness_outer = args.thickness
        settings.thickness_inner = args.thickness_inner
        settings.cloth_friction = args.friction
        settings.use_culling = args.culling == "on"
        settings.use_normal = args.normal_impulses == "on"
        colliders.append(obj)
    return colliders


def world_vertices(obj):
    depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    matrix = evaluated.matrix_world
    points = [matrix @ v.co for v in mesh.vertices]
    evaluated.to_mesh_clear()
    return points


def world_box(objects):
    lo = [math.inf] * 3
    hi = [-math.inf] * 3
    for obj in objects:
        for p in world_vertices(obj):
            for i in range(3):
                lo[i], hi[i] = min(lo[i], p[i]), max(hi[i], p[i])
    return lo, hi


def world_trees(objects):
    """BVH trees of the objects' evaluated meshes in world axes."""
    trees = []
    for obj in objects:
        points = world_vertices(obj)
        faces = [tuple(p.vertices) for p in obj.data.polygons]
        trees.append(BVHTree.FromPolygons(points, faces))
    return trees


AXES = [mathutils.Vector(d) for d in
        ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1))]


def inside(tree, point):
    """True when most of six axis rays from `point` first meet a surface from behind (leave the
    volume): a vote, since the parts are open at their joint edges."""
    behind = 0
    for direction in AXES:
        hit, normal, _, _ = tree.ray_cast(point, direction)
        behind += hit is not None and normal.dot(direction) > 0
    return behind >= 4


def inside_or_near(trees, point, margin):
    """True when `point` is within `margin` of a collider or inside it."""
    return any(tree.find_nearest(point, margin)[0] is not None or inside(tree, point)
               for tree in trees)


def torso_reach(tree, centre, z, around, far):
    """Per angle, the horizontal distance from the torso's axis to its outer skin at height z (a
    ray from `far` outside inwards; an angle the ray misses takes the larger of its neighbours',
    or the largest of all; None when most rays miss)."""
    reach = [None] * around
    for k in range(around):
        t = 2 * math.pi * k / around
        outward = mathutils.Vector((math.cos(t), math.sin(t), 0))
        start = mathutils.Vector((centre[0], centre[1], z)) + far * outward
        hit, _, _, distance = tree.ray_cast(start, -outward, far)
        reach[k] = far - distance if hit is not None else None
    known = [r for r in reach if r is not None]
    if len(known) < around // 2:
        return None
    for k in range(around):
        if reach[k] is None:
            side = [reach[(k + d) % around] for d in (-1, 1)]
            reach[k] = max([r for r in side if r is not None] or known)
    return reach


def tube_garment(colliders, margin, around=48, rings=24):
    """A tube around the torso that starts clear of every collider.

    Each ring follows the torso's own cross-section at its height (per angle, the torso's outer
    skin along a ray towards its axis, plus `margin`), so it passes between the torso and the
    arms instead of around the shoulders' width; rings that would start within `margin` of
    another part (or of a patch) or inside it are dropped, keeping the longest run of clear
    rings.
    """
    torso = [o for o in colliders if o.name.split(".")[0] == "torso"]
    if not torso:
        raise SystemExit("--generate tube needs the parts layout (an object named torso)")
    points = world_vertices(torso[0])
    lo = [min(p[i] for p in points) for i in range(3)]
    hi = [max(p[i] for p in points) for i in range(3)]
    centre = ((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2)
    far = 2 * max(hi[0] - lo[0], hi[1] - lo[1])
    torso_tree = world_trees(torso)[0]
    others = world_trees([o for o in colliders if o not in torso])
    spacing = (hi[2] - lo[2]) / rings
    clear_rings = []
    for r in range(rings):
        z = lo[2] + spacing * (r + 0.5)
        reach = torso_reach(torso_tree, centre, z, around, far)
        ring = None if reach is None else [
            (centre[0] + (reach[k] + margin) * math.cos(2 * math.pi * k / around),
             centre[1] + (reach[k] + margin) * math.sin(2 * math.pi * k / around), z)
            for k in range(around)]
        if ring and any(inside_or_near(others, mathutils.Vector(v), margin) for v in ring):
            ring = None
        clear_rings.append(ring)
    best, run = [], []
    for ring in clear_rings + [None]:
        if ring is None:
            best, run = (run if len(run) > len(best) else best), []
        else:
            run.append(ring)
    if len(best) < 2:
        raise SystemExit("--generate tube: no two rings around the torso clear of the other parts")
    vertices = [v for ring in best for v in ring]
    faces = [(r * around + a, r * around + (a + 1) % around,
              (r + 1) * around + (a + 1) % around, (r + 1) * around + a)
             for r in range(len(best) - 1) for a in range(around)]
    return vertices, faces


def sheet_garment(colliders, size, n):
    lo, hi = world_box(colliders)
    heads = [o for o in colliders if o.name.split(".")[0] == "head"]
    hlo, hhi = world_box(heads) if heads else (lo, hi)
    cx, cy = (hlo[0] + hhi[0]) / 2, (hlo[1] + hhi[1]) / 2
    z = hi[2] + 0.03
    vertices = [(cx - size / 2 + size * i / (n - 1), cy - size / 2 + size * j / (n - 1), z)
                for j in range(n) for i in range(n)]
    faces = [(j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i)
             for j in range(n - 1) for i in range(n - 1)]
    return vertices, faces


def read_obj(path, axes):
    """Vertices and faces of an OBJ in its own order (Blender's importer may reorder)."""
    vertices, faces = [], []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            fields = line.split()
            if not fields:
                continue
            if fields[0] == "v":
                try:
                    x, y, z = (float(t) for t in fields[1:4])
                except ValueError:
                    raise SystemExit(f"{path}:{number}: expected v x y z")
                vertices.append({"gltf": (x, -z, y), "blender": (x, y, z),
                                 "scan": (y, -x, z)}[axes])
            elif fields[0] == "f":
                faces.append(tuple(int(t.split("/")[0]) - 1 for t in fields[1:]))
    if not vertices or not faces:
        raise SystemExit(f"{path}: expected vertices and faces")
    return vertices, faces


def add_garment(name, vertices, faces, args, begin, end):
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(vertices, [], faces)
    mesh.update()
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    cloth = obj.modifiers.new(name="Cloth", type="CLOTH")
    cloth.settings.quality = args.quality
    cloth.settings.time_scale = args.time_scale_value
    cloth.collision_settings.collision_quality = args.collision_quality
    cloth.collision_settings.distance_min = args.cloth_distance
    cloth.point_cache.frame_start = begin
    cloth.point_cache.frame_end = end
    return obj


def write_obj(path, vertices, faces):
    with open(path, "w") as f:
        f.write("# mannequin_scene.py garment at rest, Blender world axes (+Z up), metres\n")
        for v in vertices:
            f.write("v %.6f %.6f %.6f\n" % tuple(v))
        for face in faces:
            f.write("f " + " ".join(str(i + 1) for i in face) + "\n")


def lowest_sole(colliders, scene, begin, end):
    """The lowest world z of the feet (every collider without feet) over the frames."""
    feet = [o for o in colliders if o.name.split(".")[0] in ("right_foot", "left_foot")]
    lowest = math.inf
    for frame in range(begin, end + 1):
        scene.frame_set(frame)
        lo, _ = world_box(feet or colliders)
        lowest = min(lowest, lo[2])
    return lowest


def simulate(obj, scene, begin, end, pc2_path, start_data_frame):
    """Steps the scene frame by frame (the cloth solves each in turn) and streams a PC2."""
    count = end - begin + 1
    points = len(obj.data.vertices)
    with open(pc2_path + ".tmp", "wb") as f:
        f.write(struct.pack("<12siiffi", b"POINTCACHE2\0", 1, points, float(start_data_frame),
                            1.0, count))
        for frame in range(begin, end + 1):
            scene.frame_set(frame)
            evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
            mesh = evaluated.to_mesh()
            matrix = evaluated.matrix_world
            values = []
            for v in mesh.vertices:
                values.extend(matrix @ v.co)
            evaluated.to_mesh_clear()
            f.write(struct.pack("<%df" % len(values), *values))
    os.replace(pc2_path + ".tmp", pc2_path)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    args = parse_args(argv)
    started = time.time()
    motion = read_glb_extras(args.glb)
    blend = args.out or os.path.splitext(args.glb)[0] + ".blend"
    clear_scene()
    scene = bpy.context.scene
    begin, end = set_scene_rate(scene, motion, args.frames)  # before the import: keyframes
    args.time_scale_value = cloth_time_scale(args.time_scale, float(motion["rate_hz"]))
    imported = import_glb(args.glb)
    scene.frame_set(begin)
    colliders = make_colliders(imported, args)
    report = {"glb": args.glb, "rate_hz": motion["rate_hz"], "fps": scene.render.fps,
              "fps_base": scene.render.fps_base, "frame_start": begin, "frame_end": end,
              "frames": end - begin + 1, "data_first_frame": int(motion["first_frame"]) + begin,
              "floor": motion.get("floor"), "colliders": len(colliders), "axes": "blender",
              "units": "m", "garment": None, "blend": blend,
              "cloth_time_scale": args.time_scale_value}
    if args.lowest_sole:
        report["lowest_sole_z"] = lowest_sole(colliders, scene, begin, end)
        scene.frame_set(begin)
    if args.garment or args.generate != "none":
        if args.garment:
            vertices, faces = read_obj(args.garment, args.garment_axes)
            name = os.path.splitext(os.path.basename(args.garment))[0]
        elif args.generate == "tube":
            vertices, faces, name = *tube_garment(colliders, args.tube_margin), "tube"
        else:
            vertices, faces = sheet_garment(colliders, args.sheet_size, args.sheet_vertices)
            name = "sheet"
        obj = add_garment(name, vertices, faces, args, begin, end)
        base = os.path.splitext(blend)[0] + "_" + name
        pc2 = args.pc2 or base + ".pc2"
        garment_obj = args.garment_out or os.path.splitext(pc2)[0] + ".obj"
        write_obj(garment_obj, vertices, faces)
        simulate(obj, scene, begin, end, pc2, report["data_first_frame"])
        report["garment"] = {"name": name, "vertices": len(vertices), "faces": len(faces),
                             "pc2": pc2, "mesh": garment_obj}
    scene.frame_set(begin)
    bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(blend))
    report["time_s"] = round(time.time() - started, 2)
    print(json.dumps(report), flush=True)


if __name__ == "__main__":
    main()
