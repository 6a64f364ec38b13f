# True joint centres and edge centroids of a mannequin in the neutral posture.
# Scan axes (x front, y left, z up), metres. centre = skeletal joint centre;
# edge_centroid = length-weighted centroid of the joint's segment edge (SPEC 6.1).
units: m
spine_base: [0, 0, 0.90427]
joints:
  neck: {centre: [0, 0, 1.5], edge_centroid: [0.03, 0, 1.5]}
  pelvis_torso: {centre: [0, 0, 1.045], edge_centroid: [0.03, 0, 1.045]}
  right_shoulder: {centre: [0, -0.174903, 1.43], edge_centroid: [0, -0.174903, 1.43]}
  left_shoulder: {centre: [0, 0.174903, 1.43], edge_centroid: [0, 0.174903, 1.43]}
  right_elbow: {centre: [0, -0.461847, 1.43], edge_centroid: [0, -0.461847, 1.43]}
  left_elbow: {centre: [0, 0.461847, 1.43], edge_centroid: [0, 0.461847, 1.43]}
  right_wrist: {centre: [0, -0.688985, 1.43], edge_centroid: [0, -0.688985, 1.43]}
  left_wrist: {centre: [0, 0.688985, 1.43], edge_centroid: [0, 0.688985, 1.43]}
  right_hip: {centre: [0, -0.09, 0.89], edge_centroid: [0, -0.086817273735, 0.865394294913]}
  left_hip: {centre: [0, 0.09, 0.89], edge_centroid: [0, 0.086817273735, 0.865394294913]}
  right_knee: {centre: [0, -0.09, 0.48], edge_centroid: [0, -0.09, 0.48]}
  left_knee: {centre: [0, 0.09, 0.48], edge_centroid: [0, 0.09, 0.48]}
  right_ankle: {centre: [0, -0.09, 0.08], edge_centroid: [0, -0.09, 0.08]}
  left_ankle: {centre: [0, 0.09, 0.08], edge_centroid: [0, 0.09, 0.08]}
