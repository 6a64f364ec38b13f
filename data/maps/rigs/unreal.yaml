# Canonical joints (SPEC 3) -> joints of the Unreal Engine mannequin skeleton (UE4/UE5
# SK_Mannequin and the rigs made to match it: pelvis, spine_01, thigh_l, calf_l, ...).
skeleton: Unreal Engine mannequin
joints:
  neck: neck_01.head
  pelvis_torso: spine_01.head
  right_shoulder: upperarm_r.head
  left_shoulder: upperarm_l.head
  right_elbow: lowerarm_r.head
  left_elbow: lowerarm_l.head
  right_wrist: hand_r.head
  left_wrist: hand_l.head
  right_hip: thigh_r.head
  left_hip: thigh_l.head
  right_knee: calf_r.head
  left_knee: calf_l.head
  right_ankle: foot_r.head
  left_ankle: foot_l.head
head_top: head.tail
