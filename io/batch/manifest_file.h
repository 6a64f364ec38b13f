// Batch manifest YAML -> BatchManifest (every key: docs/batch_manifest.md). Paths in the
// manifest are relative to its folder; a joint map may also be a shipped map's name.
//
//   output: out/batch                 # job folders go to <output>/<subject>/<motion>/
//   steps: [calibrate, control-points, align, patches, animate, render]
//   gates: {max_rms: 0.01, max_error: 0.02}
//   animate: {format: gltf, stride: 2}
//   align: {loss: huber}               # the step's registered keys (step_option_keys.h)
//   patches: {resolution: 24, args: [--stride, 2]}   # args: flags as they are
//   subjects:
//     - {name: fixture, mannequin: ../fixtures/mannequin,
//        model: ../fixtures/dh/full_body.yaml, stature: 1.75}
//     - {name: makehuman, mesh: base.obj, landmarks: default.mhskel,
//        segment: {group: body, units: dm, up: y, front: z}}
//   motions:
//     - {name: walk, angles: ../fixtures/dh/walking.angles}
//     - {name: cmu, mocap: 131_01.bvh, map: cmu,
//        args: [--gaps, "fill:5"]}
//     - {name: still, data: control_points.dat}
#pragma once

#include <string>

#include "batch/manifest.h"
#include "io/batch/step_option_keys.h"

namespace mannequin {

// Throws Error{file, line, field} for unknown keys, missing fields, bad values. `keys`: each
// step block's registered keys (workflows/batch_steps.h BatchStepOptionKeys; without them a
// block takes only `args` and animate's own format and stride).
BatchManifest ReadManifestFile(const std::string& path, const BatchStepKeys& keys = {});
BatchManifest ParseManifest(const std::string& name, const std::string& text,
                            const std::string& base_dir, const BatchStepKeys& keys = {});

}  // namespace mannequin
