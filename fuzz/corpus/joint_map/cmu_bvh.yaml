# Seed: data/maps/cmu_bvh.yaml without its comment lines (fuzz/README.md: smaller seeds, faster runs).
format: bvh
units: {metres_per_unit: 0.05644}   # CMU: 1 unit = 1/0.45 inch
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
  pelvis: {joint: Hips, offset: [0.00182, -0.09271, 0.14047]}
  right_upper_arm: {joint: RightShoulder, offset: [0, -0.12588, 0.1]}
  left_upper_arm: {joint: LeftShoulder, offset: [0, -0.11997, 0.1]}
  right_lower_arm: {joint: RightElbow, offset: [0, -0.09719, 0.1]}
  left_lower_arm: {joint: LeftElbow, offset: [0, -0.09245, 0.1]}
  right_upper_leg: {joint: RightHip, offset: [-0.06958, -0.19117, 0.1]}
  left_upper_leg: {joint: LeftHip, offset: [0.07036, -0.19332, 0.1]}
  right_lower_leg: {joint: RightKnee, offset: [-0.06729, -0.18488, 0.1]}
  left_lower_leg: {joint: LeftKnee, offset: [0.06682, -0.18358, 0.1]}
