output: out
steps: [calibrate, control-points, align, patches, animate, render]
gates: {max_rms: 0.01, max_error: 0.02}
animate: {format: gltf, stride: 2}
align: {args: [--loss, huber]}
subjects:
  - {name: fixture, mannequin: fixtures/mannequin, model: dh/full_body.yaml, stature: 1.75}
  - {name: mh, mesh: base.obj, landmarks: default.mhskel, segment_args: [--group, body]}
motions:
  - {name: walk, angles: dh/walking.angles}
  - {name: cmu, mocap: 131_01.bvh, map: maps/cmu.yaml, args: [--gaps, "fill:5"]}
  - {name: still, data: control_points.dat}
