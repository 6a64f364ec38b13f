    2   24    10   2
   0.0  -1.0  0.0
   1.0  0.0  0.0
   0.0  0.0  1.0
   0.1  0.0  -0.5
torso.seg
patches/head.seg
