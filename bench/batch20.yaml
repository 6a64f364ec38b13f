# A batch of 20 jobs (4 subjects x 5 motions, every step) for timing `mannequin batch`; see
# bench/README.md ("Batch"). Needs ../shared/data beside the checkout. Run from the checkout:
#   build/app/mannequin batch bench/batch20.yaml -j 2 --force
# Gates are loose: the real trials fit the one-piece-torso fixture to 5-20 mm (docs/real_data.md)
# and this run is about time, not quality.
output: ../out/bench/batch20
steps: [segment, calibrate, control-points, align, patches, animate, render]
gates: {max_rms: 0.05, max_error: 0.15}
animate: {format: gltf, stride: 2}
align: {args: [--scale-segments]}
subjects:
  - {name: fixture, mannequin: ../fixtures/mannequin,
     model: ../fixtures/dh/full_body.yaml, stature: 1.75}
  - {name: fixture_tall, mannequin: ../fixtures/mannequin,
     model: ../fixtures/dh/full_body.yaml, stature: 1.90}
  - {name: fixture_short, mannequin: ../fixtures/mannequin,
     model: ../fixtures/dh/full_body.yaml, stature: 1.60}
  - {name: makehuman, mesh: ../../shared/data/makehuman/base.obj,
     landmarks: ../../shared/data/makehuman/default.mhskel,
     model: ../fixtures/dh/full_body.yaml,
     segment_args: [--group, body, --units, dm, --up, y, --front, z]}
motions:
  - {name: walk, angles: ../fixtures/dh/walking.angles}
  - {name: cmu, mocap: ../../shared/data/cmu/131_01.bvh, map: ../data/maps/cmu_bvh.yaml}
  - {name: pig_walk, mocap: ../../shared/data/btk/PiG_Motion-FlatFoot-Full.c3d,
     map: ../data/maps/vicon_plugin_gait.yaml, args: [--gaps, "fill:10"]}
  - {name: pig_static, mocap: ../../shared/data/btk/PiG_Calibration-FlatFoot-One.c3d,
     map: ../data/maps/vicon_plugin_gait.yaml}
  - {name: opensim_walk, mocap: ../../shared/data/opensim/subject01_walk1.trc,
     map: ../data/maps/opensim_trc.yaml}
