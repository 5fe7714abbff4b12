# An object with no URDF under objects/.
objects: [999_nothing]
