image: img.png
resolution: 0.1
origin: [0, 0]
height_min: 0
height_max: 1
