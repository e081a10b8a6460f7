%YAML:1.0
---
nmarkers: 1
markersize: 4
maxCorrectionBits: 0
marker_0: "1011001110001101"
