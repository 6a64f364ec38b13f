# Canonical joints (SPEC 3) -> bones of Blender's Rigify human metarig (the names a Blender
# "Human (Meta-Rig)" armature exports, e.g. ../shared/data/bodies/male_base_mesh.glb).
# spine = pelvis bone (head between the hips), spine.001 = lumbar, spine.004 = neck.
# A value is a joint name or <bone>.head / <bone>.tail (tail: the bone's first child joint).
skeleton: Blender Rigify human metarig
joints:
  neck: spine.004.head
  pelvis_torso: spine.001.head
  right_shoulder: upper_arm.R.head
  left_shoulder: upper_arm.L.head
  right_elbow: forearm.R.head
  left_elbow: forearm.L.head
  right_wrist: hand.R.head
  left_wrist: hand.L.head
  right_hip: thigh.R.head
  left_hip: thigh.L.head
  right_knee: shin.R.head
  left_knee: shin.L.head
  right_ankle: foot.R.head
  left_ankle: foot.L.head
head_top: spine.006.tail
