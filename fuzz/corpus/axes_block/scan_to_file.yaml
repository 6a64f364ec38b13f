axes: {frontal: z, lateral: -x, up: y}
units: IN
