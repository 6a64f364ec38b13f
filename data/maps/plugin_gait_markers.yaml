# Plug-in Gait markers alone (C3D or TRC, no Vicon model outputs) -> the 24 control points of
# SPEC 3. The joint centres are computed from the standard full-body Plug-in Gait marker set
# (LASI RASI LPSI RPSI, LTHI LKNE LTIB LANK, C7 T10 CLAV STRN, LSHO LELB LWRA LWRB, both
# sides) as Plug-in Gait computes them (Vicon, "Plug-in Gait Reference Guide"; the open
# re-implementation pyCGM, Kainz/Schwartz et al. 2017, follows it line by line):
#
#  - Hips: Davis et al. (1991) regression in the pelvis frame (origin mid-ASIS, y towards LASI,
#    x forward from mid-PSIS, z up); with L the leg length, AT the ASIS-trochanter distance,
#    r the marker radius and aa half the inter-ASIS distance (mm), theta = 0.5, beta = 0.314:
#      C = 0.115 L - 15.3,  X = C cos(theta) sin(beta) - (AT + r) cos(beta),
#      Y = +-(aa - C sin(theta)),  Z = -C cos(theta) cos(beta) - (AT + r) sin(beta).
#    AT defaults to 0.1288 L - 48.56 and aa to the measured ASIS distance (Plug-in Gait's rule
#    when the subject parameter is 0).
#  - Knees and ankles: the chord function. The knee centre lies in the plane of THI, hip centre
#    and KNE, at KneeWidth/2 + r from KNE, with hip-knee-KNE a right angle; the ankle likewise
#    from TIB, knee centre and ANK with AnkleWidth/2 + r (no tibial torsion).
#  - Thorax: z down from mid(CLAV, C7) to mid(STRN, T10), x forward from mid(C7, T10) to
#    mid(CLAV, STRN); origin CLAV - r x. Shoulders: the chord from a wand (origin +
#    unit(SHO - origin) x x) through the thorax origin and SHO, ShoulderOffset + r from SHO.
#  - Elbows: the chord in the plane through the shoulder centre and ELB perpendicular to the
#    arm's plane (shoulder, ELB, wrist-bar midpoint), ElbowWidth/2 + r from ELB.
#  - Wrists: the midpoint of the wrist bar (WRA, WRB), moved WristWidth/2 + r along the normal
#    of the plane of bar midpoint, elbow centre and WRA (Vicon's outputs in ../shared/data/btk
#    lie there to 0.1 mm).
#
# Subject measurements come from the C3D's PROCESSING group (Vicon's LKneeWidth, ... or
# LeftKneeWidth, ...), in the file's units; the defaults below (metres) are used when a file
# has none (TRC, or a C3D whose value is 0): SET THEM TO YOUR SUBJECT'S MEASUREMENTS.
# Checked against Vicon's own outputs in ../shared/data/btk (tests/io/mocap/joint_map_test.cc).
#
# Map language used here (docs/real_data.md): `parameters` (named lengths, from the file or
# a default), `computed` (named points, referenced like labels), `chord` and `davis_hip`
# expressions, and lengths written as "0.5*left_knee_width + 0.5*marker_diameter" (metres).
marker_set: Vicon Plug-in Gait (markers)
orientation:
  front: [{mean: [LPSI, RPSI]}, {mean: [LASI, RASI]}]
parameters:
  # 14 mm markers (Plug-in Gait's default); the BTK trials' outputs match 16 mm (8 mm radius)
  # to 1 mm: give your markers' diameter.
  marker_diameter: {file: [MarkerDiameter], default: 0.014}
  left_leg_length: {file: [LLegLength, LeftLegLength], default: 0.90}
  right_leg_length: {file: [RLegLength, RightLegLength], default: 0.90}
  left_asis_trochanter: {file: [LAsisTrocanterDistance, LeftAsisTrocanterDistance]}
  right_asis_trochanter: {file: [RAsisTrocanterDistance, RightAsisTrocanterDistance]}
  inter_asis: {file: [InterAsisDistance]}
  left_knee_width: {file: [LKneeWidth, LeftKneeWidth], default: 0.105}
  right_knee_width: {file: [RKneeWidth, RightKneeWidth], default: 0.105}
  left_ankle_width: {file: [LAnkleWidth, LeftAnkleWidth], default: 0.07}
  right_ankle_width: {file: [RAnkleWidth, RightAnkleWidth], default: 0.07}
  left_shoulder_offset: {file: [LShoulderOffset, LeftShoulderOffset], default: 0.05}
  right_shoulder_offset: {file: [RShoulderOffset, RightShoulderOffset], default: 0.05}
  left_elbow_width: {file: [LElbowWidth, LeftElbowWidth], default: 0.08}
  right_wrist_width: {file: [RWristWidth, RightWristWidth], default: 0.04}
  left_wrist_width: {file: [LWristWidth, LeftWristWidth], default: 0.04}
  right_elbow_width: {file: [RElbowWidth, RightElbowWidth], default: 0.08}
# Classic names other labs and older marker sets give the same markers (tried when the file
# lacks the Plug-in Gait name): front and back waist for the ASIS and PSIS (Helen Hayes,
# MOTEK), shank for tibia, forearm.
synonyms:
  LASI: [LFWT]
  RASI: [RFWT]
  LPSI: [LBWT]
  RPSI: [RBWT]
  LTIB: [LSHN]
  RTIB: [RSHN]
  LFRA: [LFRM]
  RFRA: [RFRM]
computed:
  # Pelvis: a point ahead of mid-ASIS (mid-ASIS + (mid-ASIS - mid-PSIS)).
  pelvis_ahead: {weights: {LASI: 1, RASI: 1, LPSI: -0.5, RPSI: -0.5}}
  # Thorax frame [thorax_upper, thorax_lower, thorax_ahead]: e1 down, e2 forward (x).
  thorax_upper: {mean: [CLAV, C7]}
  thorax_lower: {mean: [STRN, T10]}
  thorax_ahead: {weights: {CLAV: 1, STRN: 0.5, T10: -0.5}}   # upper + (front - back)
  thorax_origin: {at: CLAV, frame: [thorax_upper, thorax_lower, thorax_ahead],
                  offset: [0, -0.5*marker_diameter, 0]}
  thorax_forward: {at: thorax_origin, frame: [thorax_upper, thorax_lower, thorax_ahead],
                   offset: [0, 0.1, 0]}
  # Shoulder wands: unit(RSHO - O) x x (right), x x unit(LSHO - O) (left).
  right_wand: {at: thorax_origin, frame: [thorax_origin, RSHO, thorax_forward],
               offset: [0, 0, 0.1]}
  left_wand: {at: thorax_origin, frame: [thorax_origin, LSHO, thorax_forward],
              offset: [0, 0, -0.1]}
  right_wrist_bar: {mean: [RWRA, RWRB]}
  left_wrist_bar: {mean: [LWRA, LWRB]}
  # Elbow planes: 0.5 m off ELB along the normal of the arm's plane (right: the other side,
  # which is Plug-in Gait's negative right elbow delta).
  right_elbow_plane: {at: RELB, frame: [RELB, {control_point: right_shoulder}, right_wrist_bar],
                      offset: [0, 0, -0.5]}
  left_elbow_plane: {at: LELB, frame: [LELB, {control_point: left_shoulder}, left_wrist_bar],
                     offset: [0, 0, 0.5]}
points:
  neck: {mean: [C7, CLAV]}
  pelvis_torso: {weights: {LASI: 0.2, RASI: 0.2, LPSI: 0.3, RPSI: 0.3}}
  right_hip: {davis_hip: right, pelvis: [RASI, LASI, RPSI, LPSI],
              leg_length: 0.5*left_leg_length + 0.5*right_leg_length,
              asis_trochanter: right_asis_trochanter, inter_asis: inter_asis,
              marker_radius: 0.5*marker_diameter}
  left_hip: {davis_hip: left, pelvis: [RASI, LASI, RPSI, LPSI],
             leg_length: 0.5*left_leg_length + 0.5*right_leg_length,
             asis_trochanter: left_asis_trochanter, inter_asis: inter_asis,
             marker_radius: 0.5*marker_diameter}
  right_knee: {chord: [RTHI, {control_point: right_hip}, RKNE],
               distance: 0.5*right_knee_width + 0.5*marker_diameter}
  left_knee: {chord: [LTHI, {control_point: left_hip}, LKNE],
              distance: 0.5*left_knee_width + 0.5*marker_diameter}
  right_ankle: {chord: [RTIB, {control_point: right_knee}, RANK],
                distance: 0.5*right_ankle_width + 0.5*marker_diameter}
  left_ankle: {chord: [LTIB, {control_point: left_knee}, LANK],
               distance: 0.5*left_ankle_width + 0.5*marker_diameter}
  right_shoulder: {chord: [right_wand, thorax_origin, RSHO],
                   distance: right_shoulder_offset + 0.5*marker_diameter}
  left_shoulder: {chord: [left_wand, thorax_origin, LSHO],
                  distance: left_shoulder_offset + 0.5*marker_diameter}
  right_elbow: {chord: [right_elbow_plane, {control_point: right_shoulder}, RELB],
                distance: 0.5*right_elbow_width + 0.5*marker_diameter}
  left_elbow: {chord: [left_elbow_plane, {control_point: left_shoulder}, LELB],
               distance: 0.5*left_elbow_width + 0.5*marker_diameter}
  # Wrist: the bar midpoint moved WristWidth/2 + r along the normal of the plane (bar
  # midpoint, elbow centre, WRA): e3 = e1 x e2 of that frame, + on the right, - on the left.
  right_wrist: {at: right_wrist_bar, frame: [right_wrist_bar, {control_point: right_elbow}, RWRA],
                offset: [0, 0, 0.5*right_wrist_width + 0.5*marker_diameter]}
  left_wrist: {at: left_wrist_bar, frame: [left_wrist_bar, {control_point: left_elbow}, LWRA],
               offset: [0, 0, -0.5*left_wrist_width - 0.5*marker_diameter]}
  # Offset points, 10 cm off each group's line, rigid with the segment's markers.
  torso: {at: {mean: [{control_point: pelvis_torso}, {control_point: neck}]},
          frame: [thorax_upper, thorax_lower, thorax_ahead], offset: [0, 0.1, 0]}
  pelvis: {at: {mean: [{control_point: right_hip}, {control_point: left_hip}]},
           frame: [RASI, LASI, pelvis_ahead], offset: [0, 0.1, 0]}
  # Limbs: e1 up the segment, e2 towards the lateral marker; e3 = e1 x e2 is forward on the
  # right, backward on the left.
  right_upper_arm: {at: {mean: [{control_point: right_shoulder}, {control_point: right_elbow}]},
                    frame: [{control_point: right_elbow}, {control_point: right_shoulder}, RELB],
                    offset: [0, 0, 0.1]}
  left_upper_arm: {at: {mean: [{control_point: left_shoulder}, {control_point: left_elbow}]},
                   frame: [{control_point: left_elbow}, {control_point: left_shoulder}, LELB],
                   offset: [0, 0, -0.1]}
  right_lower_arm: {at: {mean: [{control_point: right_elbow}, {control_point: right_wrist}]},
                    frame: [{control_point: right_wrist}, {control_point: right_elbow}, RWRA],
                    offset: [0, 0, 0.1]}
  left_lower_arm: {at: {mean: [{control_point: left_elbow}, {control_point: left_wrist}]},
                   frame: [{control_point: left_wrist}, {control_point: left_elbow}, LWRA],
                   offset: [0, 0, -0.1]}
  right_upper_leg: {at: {mean: [{control_point: right_hip}, {control_point: right_knee}]},
                    frame: [{control_point: right_knee}, {control_point: right_hip}, RKNE],
                    offset: [0, 0, 0.1]}
  left_upper_leg: {at: {mean: [{control_point: left_hip}, {control_point: left_knee}]},
                   frame: [{control_point: left_knee}, {control_point: left_hip}, LKNE],
                   offset: [0, 0, -0.1]}
  right_lower_leg: {at: {mean: [{control_point: right_knee}, {control_point: right_ankle}]},
                    frame: [{control_point: right_ankle}, {control_point: right_knee}, RANK],
                    offset: [0, 0, 0.1]}
  left_lower_leg: {at: {mean: [{control_point: left_knee}, {control_point: left_ankle}]},
                   frame: [{control_point: left_ankle}, {control_point: left_knee}, LANK],
                   offset: [0, 0, -0.1]}
