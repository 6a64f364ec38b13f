"""A picture of one frame of a cloth scene: the glb's body and the garment from its PC2 cache.

    blender -b --python scripts/blender/render_frame.py -- OUT/animation.glb GARMENT.obj \
        GARMENT.pc2 --frame K --out PICTURE.png [--size 480] [--view body|garment]

The garment OBJ and cache are those mannequin_scene.py writes (Blender world axes); K is a
data frame. Cycles on the CPU, a few samples: for docs and a quick look, not for beauty.
"""

import argparse
import math
import os
import struct
import sys

import bpy
import mathutils

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mannequin_scene  # noqa: E402  (the numpy shim, the glb's extras, the OBJ reader)


def read_pc2_frame(path, data_frame):
    with open(path, "rb") as f:
        _, _, points, start, rate, samples = struct.unpack("<12siiffi", f.read(32))
        sample = round((data_frame - start) / rate)
        if not 0 <= sample < samples:
            raise SystemExit(f"{path}: data frame {data_frame} is not in the cache")
        f.seek(32 + sample * points * 12)
        values = struct.unpack("<%df" % (3 * points), f.read(points * 12))
    return [values[3 * i:3 * i + 3] for i in range(points)]


def main():
    argv = sys.argv[sys.argv.index("--") + 1:]
    parser = argparse.ArgumentParser(prog="render_frame.py")
    parser.add_argument("glb")
    parser.add_argument("garment_obj")
    parser.add_argument("garment_pc2")
    parser.add_argument("--frame", type=int, required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--size", type=int, default=480)
    parser.add_argument("--view", choices=["body", "garment"], default="body",
                        help="frame the whole figure (default) or the garment closer")
    args = parser.parse_args(argv)
    motion = mannequin_scene.read_glb_extras(args.glb)
    mannequin_scene.clear_scene()
    scene = bpy.context.scene
    mannequin_scene.set_scene_rate(scene, motion, None)
    body = [o for o in mannequin_scene.import_glb(args.glb) if o.type == "MESH"]
    scene.frame_set(args.frame - int(motion["first_frame"]))
    _, faces = mannequin_scene.read_obj(args.garment_obj, "blender")
    mesh = bpy.data.meshes.new("garment")
    mesh.from_pydata(read_pc2_frame(args.garment_pc2, args.frame), [], faces)
    garment = bpy.data.objects.new("garment", mesh)
    scene.collection.objects.link(garment)
    material = bpy.data.materials.new("cloth")
    material.diffuse_color = (0.95, 0.9, 0.75, 1.0)  # ivory: apart from the parts' colours
    mesh.materials.append(material)
    lo, hi = mannequin_scene.world_box([garment] if args.view == "garment" else body + [garment])
    centre = mathutils.Vector([(lo[i] + hi[i]) / 2 for i in range(3)])
    extent = max(hi[i] - lo[i] for i in range(3))
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(camera)
    # In front of the figure (Blender -y is the scan's +x, where it faces), a little above.
    camera.location = centre + mathutils.Vector((0.6 * extent, -1.8 * extent, 0.4 * extent))
    camera.rotation_euler = (centre - camera.location).to_track_quat("-Z", "Y").to_euler()
    scene.camera = camera
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
    sun.rotation_euler = (math.radians(40), math.radians(20), math.radians(30))
    scene.collection.objects.link(sun)
    world = bpy.data.worlds.new("world")
    world.color = (0.9, 0.9, 0.9)
    scene.world = world
    scene.render.engine = "CYCLES"
    scene.cycles.samples = 16
    scene.cycles.use_denoising = False  # Debian builds Blender without OpenImageDenoise
    scene.render.resolution_x = scene.render.resolution_y = args.size
    scene.render.filepath = os.path.abspath(args.out)
    bpy.ops.render.render(write_still=True)
    print(args.out, flush=True)


if __name__ == "__main__":
    main()
