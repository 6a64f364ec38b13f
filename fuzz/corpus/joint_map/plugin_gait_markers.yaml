# Seed: data/maps/plugin_gait_markers.yaml without its comment lines (fuzz/README.md: smaller seeds, faster runs).
marker_set: Vicon Plug-in Gait (markers)
orientation:
  front: [{mean: [LPSI, RPSI]}, {mean: [LASI, RASI]}]
parameters:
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
computed:
  pelvis_ahead: {weights: {LASI: 1, RASI: 1, LPSI: -0.5, RPSI: -0.5}}
  thorax_upper: {mean: [CLAV, C7]}
  thorax_lower: {mean: [STRN, T10]}
  thorax_ahead: {weights: {CLAV: 1, STRN: 0.5, T10: -0.5}}   # upper + (front - back)
  thorax_origin: {at: CLAV, frame: [thorax_upper, thorax_lower, thorax_ahead],
                  offset: [0, -0.5*marker_diameter, 0]}
  thorax_forward: {at: thorax_origin, frame: [thorax_upper, thorax_lower, thorax_ahead],
                   offset: [0, 0.1, 0]}
  right_wand: {at: thorax_origin, frame: [thorax_origin, RSHO, thorax_forward],
               offset: [0, 0, 0.1]}
  left_wand: {at: thorax_origin, frame: [thorax_origin, LSHO, thorax_forward],
              offset: [0, 0, -0.1]}
  right_wrist_bar: {mean: [RWRA, RWRB]}
  left_wrist_bar: {mean: [LWRA, LWRB]}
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
  right_wrist: {at: right_wrist_bar, frame: [right_wrist_bar, {control_point: right_elbow}, RWRA],
                offset: [0, 0, 0.5*right_wrist_width + 0.5*marker_diameter]}
  left_wrist: {at: left_wrist_bar, frame: [left_wrist_bar, {control_point: left_elbow}, LWRA],
               offset: [0, 0, -0.5*left_wrist_width - 0.5*marker_diameter]}
  torso: {at: {mean: [{control_point: pelvis_torso}, {control_point: neck}]},
          frame: [thorax_upper, thorax_lower, thorax_ahead], offset: [0, 0.1, 0]}
  pelvis: {at: {mean: [{control_point: right_hip}, {control_point: left_hip}]},
           frame: [RASI, LASI, pelvis_ahead], offset: [0, 0.1, 0]}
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
