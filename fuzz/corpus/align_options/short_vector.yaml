offset_priors: {neck: {mean: [0, 0]}}
