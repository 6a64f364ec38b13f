# Canonical joints (SPEC 3) -> joints of an Adobe Mixamo rig. Mixamo's Left/Right are the
# subject's own sides. The namespace (mixamorig:, mixamorig1:, ...) may differ: names are
# matched with and without it.
skeleton: Adobe Mixamo (mixamorig)
joints:
  neck: mixamorig:Neck.head
  pelvis_torso: mixamorig:Spine.head
  right_shoulder: mixamorig:RightArm.head
  left_shoulder: mixamorig:LeftArm.head
  right_elbow: mixamorig:RightForeArm.head
  left_elbow: mixamorig:LeftForeArm.head
  right_wrist: mixamorig:RightHand.head
  left_wrist: mixamorig:LeftHand.head
  right_hip: mixamorig:RightUpLeg.head
  left_hip: mixamorig:LeftUpLeg.head
  right_knee: mixamorig:RightLeg.head
  left_knee: mixamorig:LeftLeg.head
  right_ankle: mixamorig:RightFoot.head
  left_ankle: mixamorig:LeftFoot.head
head_top: mixamorig:HeadTop_End.head
