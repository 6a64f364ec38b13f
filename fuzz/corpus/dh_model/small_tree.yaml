name: small
convention: modified
axes: {x: frontal, y: -vertical, z: -lateral}
dofs:
  - {name: a, type: prismatic, d: 0.1, a: 0, alpha: 0.5, theta: 0, limits: [-1, 1]}
  - {name: b, parent: c, type: revolute, d: 0, a: 0.2, alpha: -1.5, theta: 1}
  - {name: c, parent: base, type: revolute, d: 0.3, a: 0, alpha: 0, theta: 0}
control_points:
  neck: {dof: b, offset: [0, 0.1, 0]}
  torso: {dof: c}
calibration:
  free: [a.d, b.a, c.d]
  ratio_priors: [{lengths: [a.d, c.d], ratios: [1, 2], weight: 2}]
  symmetry: [[b, c]]
  stature: 1.75
