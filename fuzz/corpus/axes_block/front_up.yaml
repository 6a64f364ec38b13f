axes: {front: -z, up: y}
