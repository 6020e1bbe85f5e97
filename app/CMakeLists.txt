# app: the `fracture` executable, in rooms (docs/design.md): cli/ (main and the
# commands), scene/ (spec types and YAML loaders), mesh_io/ (meshing and mesh files),
# run/ (world building, the frame loop and its outputs), study/ (probes and studies).
# Everything but cli/main.cpp goes in a library so the tests can drive scene loading,
# meshing and the frame loop directly.
file(GLOB_RECURSE APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(fracture_app STATIC ${APP_SOURCES})
target_include_directories(fracture_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fracture_app PUBLIC fracture_sim fracture_collide fracture_render
  yaml-cpp CLI11::CLI11 gmsh::gmsh TBB::tbb)
target_compile_definitions(fracture_app PUBLIC FRACTURE_VERSION="${PROJECT_VERSION}")
add_executable(fracture cli/main.cpp)
target_link_libraries(fracture PRIVATE fracture_app)
