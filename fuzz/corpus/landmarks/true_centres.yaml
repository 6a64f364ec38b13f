0# True joint centres of the synthetic fixture mannequin (body/synth_mannequin, stature 1.75 m),
# scan axes (x front, y left, z up), metres. Neck and pelvis_torso are the spinal centres,
# 3 cm behind their edge centroids.
units: m
up: z
front: x
joints:
  neck: [0, 0, 1.5]
  pelvis_torso: [0, 0, 1.045]
  right_shoulder: [0, -0.174903, 1.43]
  left_shoulder: [0, 0.174903, 1.43]
  right_elbow: [0, -0.461847, 1.43]
  left_elbow: [0, 0.461847, 1.43]
  right_wrist: [0, -0.688985, 1.43]
  left_wrist: [0, 0.688985, 1.43]
  right_hip: [0, -0.09, 0.89]
  left_hip: [0, 0.09, 0.89]
  right_knee: [0, -0.09, 0.48]
  left_knee: [0, 0.09, 0.48]
  right_ankle: [0, -0.09, 0.08]
  left_ankle: [0, 0.09, 0.08]
