# One library per folder; dependencies point one way: core <- grasp <- cli, core <- sim,
# core <- render, grasp <- orange, sim <- plan.
add_subdirectory(core)
add_subdirectory(grasp)
add_subdirectory(sim)
add_subdirectory(plan)
add_subdirectory(render)
add_subdirectory(orange)
add_subdirectory(experiment)
add_subdirectory(cli)
