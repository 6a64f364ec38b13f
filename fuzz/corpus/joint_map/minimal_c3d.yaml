format: c3d
units: mm
axes: {frontal: -y, lateral: x, up: z}
points:
  neck: {mean: [C7, CLAV]}
  pelvis_torso: {weights: {LASI: 0.2, RASI: 0.2, LPSI: 0.3, RPSI: 0.3}}
  right_shoulder: RHUP
  left_shoulder: LHUP
  right_elbow: RHUO
  left_elbow: LHUO
  right_wrist: RRAO
  left_wrist: LRAO
  right_hip: RFEP
  left_hip: LFEP
  right_knee: RFEO
  left_knee: LFEO
  right_ankle: RTIO
  left_ankle: LTIO
  torso: STRN
  pelvis: {at: PELO, frame: [PELO, PELP, PELA], offset: [0, 0.1, 0]}
  right_upper_arm: {at: {mean: [RHUP, RHUO]}, frame: [RHUO, RHUP, RHUA], offset: [0, 0.1, 0]}
  left_upper_arm: {at: {mean: [LHUP, LHUO]}, frame: [LHUO, LHUP, LHUA], offset: [0, 0.1, 0]}
  right_lower_arm: {at: {mean: [RHUO, RRAO]}, frame: [RRAO, RRAP, RRAA], offset: [0, 0.1, 0]}
  left_lower_arm: {at: {mean: [LHUO, LRAO]}, frame: [LRAO, LRAP, LRAA], offset: [0, 0.1, 0]}
  right_upper_leg: {at: {mean: [RFEP, RFEO]}, frame: [RFEO, RFEP, RFEA], offset: [0, 0.1, 0]}
  left_upper_leg: {at: {mean: [LFEP, LFEO]}, frame: [LFEO, LFEP, LFEA], offset: [0, 0.1, 0]}
  right_lower_leg: {at: {mean: [RFEO, RTIO]}, frame: [RTIO, RTIP, RTIA], offset: [0, 0.1, 0]}
  left_lower_leg: {at: {mean: [LFEO, LTIO]}, frame: [LTIO, LTIP, LTIA], offset: [0, 0.1, 0]}
