# CMU BVH (Acclaim-derived skeleton of ../shared/data/cmu/131_01.bvh) -> the 24 control
# points of SPEC 3. Joint positions are the BVH joints' origins: LeftHip is the hip centre,
# LeftShoulder the shoulder (LeftCollar is the clavicle), LeftWrist the wrist.
# Offset points: {joint: J, offset: [x, y, z]} is J + world_from_J * offset, the offset in
# metres in J's own axes (the file's rest-pose axes), so the point moves rigidly with the
# segment J rotates. Each limb offset = half the child joint's OFFSET (the middle of the
# segment, converted at 0.05644 m per unit) + 0.10 m along +Z (frontal in the rest pose).
format: bvh
units: {metres_per_unit: 0.05644}   # CMU: 1 unit = 1/0.45 inch
# Rest pose: +Y up, facing +Z, the subject's left towards +X (LeftHip has OFFSET x > 0).
axes: {frontal: z, lateral: x, up: y}
points:
  neck: Neck
  pelvis_torso: Hips
  right_shoulder: RightShoulder
  left_shoulder: LeftShoulder
  right_elbow: RightElbow
  left_elbow: LeftElbow
  right_wrist: RightWrist
  left_wrist: LeftWrist
  right_hip: RightHip
  left_hip: LeftHip
  right_knee: RightKnee
  left_knee: LeftKnee
  right_ankle: RightAnkle
  left_ankle: LeftAnkle
  torso: {joint: Chest2, offset: [0, 0, 0.1]}
  # Middle of the hip centres (OFFSETs (+-1.2, -1.64261, 0.71711)) + 0.10 m frontal.
  pelvis: {joint: Hips, offset: [0.00182, -0.09271, 0.14047]}
  right_upper_arm: {joint: RightShoulder, offset: [0, -0.12588, 0.1]}
  left_upper_arm: {joint: LeftShoulder, offset: [0, -0.11997, 0.1]}
  right_lower_arm: {joint: RightElbow, offset: [0, -0.09719, 0.1]}
  left_lower_arm: {joint: LeftElbow, offset: [0, -0.09245, 0.1]}
  right_upper_leg: {joint: RightHip, offset: [-0.06958, -0.19117, 0.1]}
  left_upper_leg: {joint: LeftHip, offset: [0.07036, -0.19332, 0.1]}
  right_lower_leg: {joint: RightKnee, offset: [-0.06729, -0.18488, 0.1]}
  left_lower_leg: {joint: LeftKnee, offset: [0.06682, -0.18358, 0.1]}
