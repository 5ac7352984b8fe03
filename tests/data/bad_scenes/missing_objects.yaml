# A scene without objects.
format: 1
camera: {position: [0, 0, 5]}
