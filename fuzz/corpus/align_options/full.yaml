target_sigma: 0.004
weights: {right_wrist: 0.5, left_ankle: 0}
offset_priors:
  neck: {mean: [-0.025, 0, 0.001], sigma: [0.02, 0.003, 0.01]}
  left_hip: {sigma: [0.004, 0.01, 0.01]}
twist_weight: 0.1
torso_twist_weight: 0.0
scale_segments: true
scale_sigma: 0.1
loss: cauchy
loss_scale: 0.01
max_iterations: 50
axes: {front: -y, up: z}
