1# Canonical joints (SPEC 3) -> joints of MakeHuman's default skeleton (default.mhskel).
# A value is a key of the skeleton's "joints" table or <bone>.head / <bone>.tail.
skeleton: MakeHuman default skeleton (default.mhskel, version 110)
joints:
  neck: neck01.head
  pelvis_torso: spine03.head
  right_shoulder: upperarm01.R.head
  left_shoulder: upperarm01.L.head
  right_elbow: lowerarm01.R.head
  left_elbow: lowerarm01.L.head
  right_wrist: wrist.R.head
  left_wrist: wrist.L.head
  right_hip: upperleg01.R.head
  left_hip: upperleg01.L.head
  right_knee: lowerleg01.R.head
  left_knee: lowerleg01.L.head
  right_ankle: foot.R.head
  left_ankle: foot.L.head
head_top: head.tail
