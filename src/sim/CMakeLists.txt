orangesim_library(sim
  SOURCES body.cc detail_configuration.cc detail_joint_rows.cc detail_link_responses.cc
          detail_multibody_builder.cc detail_solver.cc detail_solver_contacts.cc
          gripper_controller.cc hand_controller.cc joint_controller.cc mesh.cc scene.cc
          urdf_edit.cc urdf_loader.cc world.cc ycb_object.cc
  PUBLIC orangesim::core urdfdom::urdfdom_model ${BULLET_LIBRARIES}
  PRIVATE tinyxml2::tinyxml2)
target_include_directories(orangesim_sim SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS})
target_compile_definitions(orangesim_sim PUBLIC ${BULLET_DEFINITIONS})
