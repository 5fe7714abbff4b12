# One library per folder; dependencies point one way: core <- grasp <- cli.
add_subdirectory(core)
add_subdirectory(grasp)
add_subdirectory(cli)
