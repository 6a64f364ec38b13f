axes: {x: lateral, y: vertical, z: frontal}
units: mm
