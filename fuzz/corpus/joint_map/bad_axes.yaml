axes: {frontal: x, lateral: x, up: z}
points: {neck: {control_point: neck}}
