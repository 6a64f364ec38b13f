0joints:
  neck: [0, 0, 1.5]
planes:
  neck: {normal: [0, 0, 1]}
