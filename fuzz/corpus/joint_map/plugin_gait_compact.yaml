# Seed: data/maps/plugin_gait_markers.yaml cut to one of each form, the rest plain labels.
marker_set: Vicon Plug-in Gait (markers)
orientation:
  front: [{mean: [LPSI, RPSI]}, {mean: [LASI, RASI]}]
parameters:
  marker_diameter: {file: [MarkerDiameter], default: 0.014}
  leg_length: {file: [LLegLength, LeftLegLength], default: 0.90}
  asis_trochanter: {file: [LAsisTrocanterDistance]}
  inter_asis: 0.25
  knee_width: {file: [LKneeWidth], default: 0.105}
computed:
  pelvis_ahead: {weights: {LASI: 1, RASI: 1, LPSI: -0.5, RPSI: -0.5}}
  thorax_upper: {mean: [CLAV, C7]}
  thorax_origin: {at: CLAV, frame: [thorax_upper, STRN, pelvis_ahead],
                  offset: [0, -0.5*marker_diameter, 0]}
points:
  neck: {mean: [C7, CLAV]}
  pelvis_torso: {weights: {LASI: 0.2, RASI: 0.2, LPSI: 0.3, RPSI: 0.3}}
  right_hip: {davis_hip: right, pelvis: [RASI, LASI, RPSI, LPSI], leg_length: leg_length,
              asis_trochanter: asis_trochanter, inter_asis: inter_asis,
              marker_radius: 0.5*marker_diameter}
  left_hip: LHJC
  right_knee: {chord: [RTHI, {control_point: right_hip}, RKNE],
               distance: 0.5*knee_width + 0.5*marker_diameter}
  left_knee: LKJC
  right_ankle: RAJC
  left_ankle: LAJC
  right_shoulder: RSJC
  left_shoulder: LSJC
  right_elbow: REJC
  left_elbow: LEJC
  right_wrist: {at: RWRA, frame: [RWRA, {control_point: right_elbow}, RWRB],
                offset: [0, 0, 0.5*marker_diameter]}
  left_wrist: LWJC
  torso: {at: {mean: [{control_point: pelvis_torso}, {control_point: neck}]},
          frame: [thorax_upper, thorax_origin, pelvis_ahead], offset: [0, 0.1, 0]}
  pelvis: PELO
  right_upper_arm: RUPA
  left_upper_arm: LUPA
  right_lower_arm: RFRA
  left_lower_arm: LFRA
  right_upper_leg: RTHI
  left_upper_leg: LTHI
  right_lower_leg: RTIB
  left_lower_leg: LTIB
