units: m
spine_base: [0, 0, 1]
joints: {}
