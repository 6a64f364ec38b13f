steps: [align]
subjects: [{name: a, mannequin: m}]
motions: [{name: s, data: d.dat}]
