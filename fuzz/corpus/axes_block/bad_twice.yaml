axes:
  x: lateral
  y: lateral
  z: -frontal
units: yd
