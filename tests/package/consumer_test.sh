#!/usr/bin/env bash
# Installs the built project into a temporary prefix, then configures and builds a tiny
# consumer against it with find_package(mannequin) and runs it on a fixture.
set -euo pipefail
build_dir=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$source_dir/tests/package/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" -j 2 >/dev/null
out=$("$work/build/consumer" "$source_dir/fixtures/package/tube.seg")
echo "$out"
[ "$out" = "loops 2" ]
test -x "$work/prefix/bin/mannequin"
# The shipped maps are installed where `--map NAME` looks first (beside the binary).
for map in vicon_plugin_gait cmu_bvh opensim_trc; do test -f "$work/prefix/share/mannequin/maps/$map.yaml"; done
# The installed CLI writes video through the plugin installed beside it (lib/mannequin/), not
# the one in the build tree: LD_DEBUG=files names every object the loader opens.
test -f "$work/prefix/lib/mannequin/libmannequin_video_plugin.so"
LD_DEBUG=files "$work/prefix/bin/mannequin" render --mannequin "$source_dir/fixtures/mannequin" \
  --data "$source_dir/fixtures/mannequin/control_points.dat" --video "$work/walk.avi" \
  >/dev/null 2>"$work/loader.log"
grep -q "file=$work/prefix/lib/mannequin/libmannequin_video_plugin.so" "$work/loader.log"
# ... and draws through the render plugin installed beside it.
test -f "$work/prefix/lib/mannequin/libmannequin_render_plugin.so"
grep -q "file=$work/prefix/lib/mannequin/libmannequin_render_plugin.so" "$work/loader.log"
test -s "$work/walk.avi"
echo "video through $work/prefix/lib/mannequin/libmannequin_video_plugin.so"
