# One library per folder, one CMake target each (orangesim_<lib>, alias orangesim::<lib>).
# Dependencies point one way (docs/ARCHITECTURE.md has the graph), and the build enforces them:
# each library's include root holds only a link to its own folder
# (build/include/<lib>/<lib> -> src/<lib>), so a file sees the headers of its own library and of
# the libraries it links (PUBLIC ones passing on to whoever links it), and no others: including a
# header of a library it does not link fails to compile.
function(orangesim_library name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(orangesim_${name} ${L_SOURCES})
  add_library(orangesim::${name} ALIAS orangesim_${name})
  set(root ${PROJECT_BINARY_DIR}/include/${name})
  if(NOT IS_SYMLINK ${root}/${name})
    file(MAKE_DIRECTORY ${root})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/${name} SYMBOLIC)
  endif()
  target_include_directories(orangesim_${name} PUBLIC ${root})
  target_compile_features(orangesim_${name} PUBLIC cxx_std_17)
  target_link_libraries(orangesim_${name} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
endfunction()

add_subdirectory(core)
add_subdirectory(grasp)
add_subdirectory(orange)
add_subdirectory(sim)
add_subdirectory(plan)
add_subdirectory(render)
add_subdirectory(scene)
add_subdirectory(trial)
add_subdirectory(dataset)
add_subdirectory(scenario)
add_subdirectory(experiment)
add_subdirectory(sweep)
add_subdirectory(proposers)
add_subdirectory(cli)
