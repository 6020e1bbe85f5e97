# app: the `fracture` executable. Everything but main.cpp goes in a library so the
# tests can drive scene loading, meshing and the frame loop directly.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(fracture_app STATIC ${APP_SOURCES})
target_include_directories(fracture_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fracture_app PUBLIC fracture_sim fracture_collide fracture_render
  yaml-cpp CLI11::CLI11 gmsh::gmsh TBB::tbb)
target_compile_definitions(fracture_app PUBLIC FRACTURE_VERSION="${PROJECT_VERSION}")
add_executable(fracture main.cpp)
target_link_libraries(fracture PRIVATE fracture_app)
