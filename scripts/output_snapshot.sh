#!/usr/bin/env bash
# Runs the demo and the commands that moved to workflows/ (render, animate, control-points,
# torques, inspect, landmarks, segment, patches, retarget, synth, batch) on the fixtures and the
# shared data, and prints one "sha256  path" line per file made (JSON with its time keys
# blanked) plus every command's stdout, so that two builds can be compared:
# scripts/output_snapshot.sh BIN OUT > a.txt, then diff a.txt b.txt.
# Usage: scripts/output_snapshot.sh build/app/mannequin /tmp/snapshot
set -euo pipefail
bin=$(realpath "$1")
out=$2
src=$(cd "$(dirname "$0")/.." && pwd)
cd "$src"
log="$out/stdout.txt"
run() {  # every command's stdout and stderr, its output paths made relative to $out
  echo "\$ $*" | sed "s#$out#OUT#g" >>"$log"
  "$bin" "$@" 2>&1 | sed -E "s#$out#OUT#g; s#\([0-9.]+ s\)#(T s)#g; s#/work/[a-z0-9_-]+/data/maps#SRC/data/maps#g" >>"$log" || echo "exit $?" >>"$log"
}
if [[ "${3:-}" != --digest-only ]]; then
rm -rf "$out" && mkdir -p "$out"
run demo --out "$out/demo" --fixtures "$src/fixtures"
run synth --out "$out/synth" --loop-nodes 16
run fk --model fixtures/dh/full_body.yaml --angles fixtures/dh/walking.angles --out "$out/walk.dat"
m=fixtures/mannequin
run animate --mannequin $m --data "$out/walk.dat" --out "$out/walk.glb"
run animate --mannequin $m --data "$out/walk.dat" --out "$out/walk_skinned.glb" --layout skinned
run animate --mannequin $m --data "$out/walk.dat" --out "$out/frames" --format obj --frames 0:50 --stride 10
run animate --mannequin $m --data "$out/walk.dat" --out "$out/ply" --format ply --frames 0:3 --velocities --accelerations
run animate --mannequin $m --data "$out/walk.dat" --out "$out/seg" --format seg --frames 5:7 --rest-frame 5 --floor keep
run animate --mannequin $m --data "$out/walk.dat" --out "$out/patched.glb" --patches "$out/demo/fixture/walk/patches" --frames 0:20
run render --mannequin $m --data "$out/walk.dat" --sheet 6 --out "$out/walk.png"
run render --mannequin $m --data "$out/walk.dat" --frame 30 --out "$out/frame30.png" --targets "$out/walk.dat" --floor keep
run render --mannequin $m --out "$out/rest.png" --width 320 --height 240
run render --mannequin $m --data "$out/walk.dat" --frames 0:12 --video "$out/walk.avi" --stride 2
run render --mannequin $m --data "$out/walk.dat" --sheet 3 --out "$out/res.png" --residuals "$out/demo/fixture/walk/align.json"
run render --residuals "$out/demo/fixture/walk/align.json" --out "$out/residuals_only.png"
run control-points --from mocap --mocap ../shared/data/cmu/131_01.bvh --map cmu --frames 0:40 --out "$out/cmu.dat"
run control-points --from mocap --mocap ../shared/data/cmu/131_01.bvh --map auto --frames 0:10 --gaps fill:3 --out "$out/cmu_auto.dat"
run control-points --from dh --model fixtures/dh/full_body.yaml --angles fixtures/dh/walking.angles --frames 0:30 --stride 3 --out "$out/dh.dat"
run inspect ../shared/data/cmu/131_01.bvh --frame 0
run inspect ../shared/data/cmu/131_01.bvh --frames 0:2 --json --map cmu
run landmarks --mesh ../shared/data/bodies/smpl_man_tpose.obj --up y --front z --out "$out/smpl.yaml" --png "$out/smpl.png"
run landmarks --mesh ../shared/data/makehuman/base.obj --group body --out "$out/mh.yaml"
run segment --mesh ../shared/data/bodies/smpl_man_tpose.obj --up y --front z --out "$out/seg_smpl" --report "$out/seg_smpl.json" --png "$out/seg_smpl.png"
run segment --mesh ../shared/data/bodies/male_base_mesh.glb --out "$out/seg_glb" --report "$out/seg_glb.json"
run segment --mesh ../shared/data/makehuman/base.obj --group body --landmarks ../shared/data/makehuman/default.mhskel --out "$out/seg_mh" --report "$out/seg_mh.json" --cap-holes
run segment --mesh ../shared/data/bodies/smpl_man_tpose.obj --up y --front z --units mm --out "$out/seg_refused"
run patches --mannequin $m --out "$out/patches" --report "$out/patches.json"
run patches --mannequin $m --out "$out/patches_walk" --data "$out/walk.dat" --frames 0:40 --stride 4 --json
run retarget --mocap ../shared/data/cmu/131_01.bvh --map cmu --mannequin "$out/seg_glb" --out "$out/retarget" --frames 0:60
printf '# frame segment node fx fy fz\n0 right_hand 7 0 0 -10\n1 right_hand 7 0 0 -10\n2 torso 3 1 0 0\n' >"$out/cloth.forces"
run torques --model fixtures/dh/full_body.yaml --angles fixtures/dh/walking.angles --mannequin $m --forces "$out/cloth.forces" --out "$out/t.json"
run torques --data "$out/walk.dat" --mannequin $m --forces "$out/cloth.forces" --out "$out/w.json" --report "$out/w_report.md"
run render --torques "$out/t.json" --out "$out/torques.png"
cat >"$out/manifest.yaml" <<YAML
output: $out/batch
steps: [control-points, align, animate, render]
animate: {format: obj, stride: 20}
subjects:
  - {name: fixture, mannequin: $src/fixtures/mannequin}
motions:
  - {name: cmu, mocap: $src/../shared/data/cmu/131_01.bvh, map: cmu}
YAML
run batch "$out/manifest.yaml" -j 1 --markdown "$out/batch.md"
fi
# Every file, JSON and XML with times and absolute paths normalised.
norm=$(mktemp)
trap 'rm -f "$norm"' EXIT
cat >"$norm" <<'SED'
s#/work/[a-z0-9_-]+/data/maps#SRC/data/maps#g
s#/work/[a-z0-9_-]+/fixtures#SRC/fixtures#g
/"time_s": \{/,/\}/ s#": *[0-9.e+-]+#": T#
s#"(frames_per_s|time_s|seconds|time|wall_s|started|finished|date|duration_s|elapsed_s)": *[0-9.e+"T:Z-]+#"\1": T#g
s#time="[0-9.]+"#time="T"#g
s#\| [0-9]+\.[0-9]+ \| ([^|]*)\|$#| T | \1|#
s#"hash": *"[0-9a-f]+"#"hash": H#g
s#[0-9.]+ s\)#T s)#g
SED
find "$out" -type f ! -name stdout.txt ! -path '*/logs/*' ! -name '*.log' | sort | while read -r f; do
  rel=${f#"$out"/}
  case "$f" in
  *.json | *.md | *.xml | *.meta | *.yaml | *.txt)
    sed "s#$out#OUT#g" "$f" | sed -E -f "$norm" | sha256sum | sed "s#-#$rel#"
    ;;
  *) sha256sum "$f" | sed "s#$f#$rel#" ;;
  esac
done
cat "$log"
