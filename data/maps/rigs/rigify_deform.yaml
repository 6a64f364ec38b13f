# Canonical joints (SPEC 3) -> deform bones of a generated Blender Rigify rig (DEF-*), the
# bones a game export of a Rigify character keeps.
skeleton: Blender Rigify generated rig (deform bones)
joints:
  neck: DEF-spine.004.head
  pelvis_torso: DEF-spine.001.head
  right_shoulder: DEF-upper_arm.R.head
  left_shoulder: DEF-upper_arm.L.head
  right_elbow: DEF-forearm.R.head
  left_elbow: DEF-forearm.L.head
  right_wrist: DEF-hand.R.head
  left_wrist: DEF-hand.L.head
  right_hip: DEF-thigh.R.head
  left_hip: DEF-thigh.L.head
  right_knee: DEF-shin.R.head
  left_knee: DEF-shin.L.head
  right_ankle: DEF-foot.R.head
  left_ankle: DEF-foot.L.head
head_top: DEF-spine.006.tail
