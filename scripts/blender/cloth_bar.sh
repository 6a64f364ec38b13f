#!/bin/sh
# Issue 28's cloth bar, by hand (minutes of CPU; docs/cloth.md has today's figures). Bar: after
# frame 30 at most 0.5 % of the garment's vertices inside the body, none deeper than 10 mm,
# measured by `mannequin clearance`.
#
#   scripts/blender/cloth_bar.sh sheet|tube [OUT_DIR] [extra mannequin_scene.py options...]
#
# sheet: MakeHuman segmented from its skeleton, aligned to CMU 131_01 frames 0-119 (120 Hz),
#   patches fitted to those frames, the glb with the patches, a 65 x 65 sheet (0.9 m) dropped
#   from 3 cm above the head (`--generate sheet`).
# tube: the fixture mannequin through its DH walk (201 frames, 100 Hz), patches fitted to the
#   walk, the generated tube around the torso (`--generate tube`).
# Both through Blender's cloth with mannequin_scene.py's defaults. The body's files are made
# once per OUT_DIR (delete it to remake them). MANNEQUIN (default build/app/mannequin) and DATA
# (default ../shared/data) may be set.
set -eu
case=${1:?sheet or tube}
shift
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-/tmp/mannequin_cloth_bar_$case}
[ $# -gt 0 ] && shift
bin=${MANNEQUIN:-$root/build/app/mannequin}
data=${DATA:-$root/../shared/data}
mkdir -p "$out"
cd "$out"
if [ ! -f body.glb ]; then
  if [ "$case" = sheet ]; then
    "$bin" segment --mesh "$data/makehuman/base.obj" --group body --units dm --up y --front z \
      --landmarks "$data/makehuman/default.mhskel" --out segmented > segment.log 2>&1
    "$bin" control-points --from mocap --mocap "$data/cmu/131_01.bvh" \
      --map "$root/data/maps/cmu_bvh.yaml" --frames 0:120 --out motion.dat > control_points.log 2>&1
    "$bin" align --mannequin segmented --targets motion.dat --out body --report align.json \
      > align.log 2>&1
  else
    "$bin" fk --model "$root/fixtures/dh/full_body.yaml" --angles "$root/fixtures/dh/walking.angles" \
      --out motion.dat > fk.log 2>&1
    cp -r "$root/fixtures/mannequin" body
  fi
  "$bin" patches --mannequin body --data motion.dat --out patches --report patches.json \
    > patches.log 2>&1
  "$bin" animate --mannequin body --patches patches --data motion.dat --out body.glb \
    > animate.log 2>&1
fi
blender -b --factory-startup --python "$here/mannequin_scene.py" -- body.glb --out scene.blend \
  --generate "$case" "$@" > blender.log 2>&1
tail -n 1 blender.log
"$bin" clearance --mannequin body --patches patches --data motion.dat \
  --garment "scene_$case.pc2" --garment-mesh "scene_$case.obj" --axes blender \
  --out clearance.json > clearance.log 2>&1
python3 - clearance.json <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
n = c["garment_vertices"]
first = c["frames"][0]
late = [f for f in c["frames"] if f["frame"] > 30]
worst = max(late, key=lambda f: f["inside"])
deep = max(late, key=lambda f: f["deepest"])
where = {}
for f in late:
    for name, s in f["segments"].items():
        where[name] = max(where.get(name, 0), s["inside"])
met = worst["inside"] <= 0.005 * n and deep["deepest"] <= 0.010
print(f"frame 0: {first['inside']} inside; after frame 30: at most {worst['inside']} of {n} "
      f"vertices inside ({100.0 * worst['inside'] / n:.2f} %, frame {worst['frame']}), deepest "
      f"{1000.0 * deep['deepest']:.1f} mm (frame {deep['frame']}); most per segment "
      f"{ {k: v for k, v in where.items() if v} }; bar 0.5 % and 10 mm: "
      f"{'MET' if met else 'NOT MET'}")
PY
