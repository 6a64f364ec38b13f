format: trc
units: mm
synonyms: {LASI: [LFWT], RASI: RFWT, J3: [X3, Y3]}
points:
  neck: C7
  pelvis_torso: {mean: [LASI, RASI]}
  right_shoulder: J3
  left_shoulder: J4
  right_elbow: J5
  left_elbow: J6
  right_wrist: J7
  left_wrist: J8
  right_hip: J9
  left_hip: J10
  right_knee: J11
  left_knee: J12
  right_ankle: J13
  left_ankle: J14
  torso: J15
  pelvis: J16
  right_upper_arm: J17
  left_upper_arm: J18
  right_lower_arm: J19
  left_lower_arm: J20
  right_upper_leg: J21
  left_upper_leg: J22
  right_lower_leg: J23
  left_lower_leg: J24
