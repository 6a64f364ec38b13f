# SPEC 5.1 golden case: the 25-DOF chain from the global origin to the right wrist,
# standard DH, numbers exactly as the SPEC prints them (pi/2 rounded to 1.570796).
# With golden_first_step.angles the wrist is at (-0.332, 0.871, 0.455) in DH axes.
name: golden_right_arm
convention: standard
axes: {x: lateral, y: vertical, z: frontal}
dofs:
  - {name: global_tz, type: prismatic, d: 0, a: 0, alpha: 1.570796, theta: 1.570796}  # row 1
  - {name: global_tx, type: prismatic, d: 0, a: 0, alpha: 1.570796, theta: 1.570796}  # row 2
  - {name: global_ty, type: prismatic, d: 0.778413, a: 0, alpha: 1.570796, theta: 1.570796}  # row 3
  - {name: global_rz, type: revolute, d: 0, a: 0, alpha: 1.570796, theta: 1.570796}  # row 4
  - {name: global_rx, type: revolute, d: 0, a: 0, alpha: 1.570796, theta: 1.570796}  # row 5
  - {name: spine_1, type: revolute, d: 0.086630, a: 0, alpha: 1.570796, theta: 1.570796}  # row 6
  - {name: spine_2, type: revolute, d: 0, a: 0, alpha: 1.570796, theta: 1.570796}  # row 7
  - {name: spine_3, type: revolute, d: 0, a: 0, alpha: 1.570796, theta: 1.570796}  # row 8
  - {name: spine_4, type: revolute, d: 0.054160, a: 0, alpha: 1.570796, theta: 1.570796}  # row 9
  - {name: spine_5, type: revolute, d: 0, a: 0, alpha: 1.570796, theta: 1.570796}  # row 10
  - {name: spine_6, type: revolute, d: 0, a: 0, alpha: 1.570796, theta: 1.570796}  # row 11
  - {name: spine_7, type: revolute, d: 0.072677, a: 0, alpha: 1.570796, theta: 1.570796}  # row 12
  - {name: spine_8, type: revolute, d: 0, a: 0, alpha: 1.570796, theta: 1.570796}  # row 13
  - {name: spine_9, type: revolute, d: 0, a: 0, alpha: 1.570796, theta: 1.570796}  # row 14
  - {name: spine_10, type: revolute, d: 0.080113, a: 0, alpha: 1.570796, theta: 1.570796}  # row 15
  - {name: spine_11, type: revolute, d: 0, a: 0, alpha: 1.570796, theta: 1.570796}  # row 16
  - {name: spine_12, type: revolute, d: 0, a: 0, alpha: 1.570796, theta: 1.570796}  # row 17
  - {name: r_clavicle_1, type: revolute, d: 0.232150, a: 0.017353, alpha: -1.570796, theta: -1.570796}  # row 18
  - {name: r_shoulder_1, type: revolute, d: 0, a: 0, alpha: 1.570796, theta: 0}  # row 19
  - {name: r_shoulder_2, type: revolute, d: 0, a: 0.157550, alpha: -1.570796, theta: 0}  # row 20
  - {name: r_shoulder_3, type: revolute, d: 0, a: 0, alpha: 1.570796, theta: 0}  # row 21
  - {name: r_elbow_1, type: revolute, d: 0, a: 0, alpha: 1.570796, theta: 1.570796}  # row 22
  - {name: r_elbow_2, type: revolute, d: 0.286944, a: 0, alpha: 1.570796, theta: 1.570796}  # row 23
  - {name: r_wrist_1, type: revolute, d: 0, a: 0, alpha: -1.570796, theta: 0}  # row 24
  - {name: r_wrist_2, type: revolute, d: 0.227138, a: 0, alpha: 1.570796, theta: 0}  # row 25
control_points:
  right_wrist: {dof: r_wrist_2, offset: [0, 0, 0]}
