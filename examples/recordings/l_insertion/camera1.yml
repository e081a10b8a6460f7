%YAML:1.0
---
image_width: 640
image_height: 360
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 660., 0., 3.1950000000000000e+02, 0., 660.,
       1.7950000000000000e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -5.0000000000000003e-02, 5.0000000000000003e-02,
       2.9999999999999997e-04, -2.0000000000000001e-04,
       -1.0000000000000000e-02 ]
