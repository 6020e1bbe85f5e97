# render: pictures. Triangle meshes with tags in, PNG out. Knows nothing of sim.
# Backends are optional: FRACTURE_WITH_EMBREE / FRACTURE_WITH_OSMESA (root options)
# decide which sources are compiled and which FRACTURE_HAVE_* definitions are set;
# makeRenderer() reports a backend that was left out.
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT FRACTURE_WITH_EMBREE)
  list(REMOVE_ITEM RENDER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/embree_renderer.cpp
                                  ${CMAKE_CURRENT_SOURCE_DIR}/embree_scene.cpp)
endif()
if(NOT FRACTURE_WITH_OSMESA)
  list(REMOVE_ITEM RENDER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/osmesa_renderer.cpp
                                  ${CMAKE_CURRENT_SOURCE_DIR}/osmesa_shaders.cpp)
endif()
add_library(fracture_render STATIC ${RENDER_SOURCES})
target_include_directories(fracture_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fracture_render PUBLIC Eigen3::Eigen PNG::PNG TBB::tbb)
if(FRACTURE_WITH_EMBREE)
  target_link_libraries(fracture_render PRIVATE embree)
  target_compile_definitions(fracture_render PUBLIC FRACTURE_HAVE_EMBREE)
endif()
if(FRACTURE_WITH_OSMESA)
  # OSMesa exports the gl* entry points itself: never link libGL (glGetString would
  # return NULL and nothing would render, see docs/design.md, Libraries).
  target_link_libraries(fracture_render PRIVATE PkgConfig::OSMESA)
  target_compile_definitions(fracture_render PUBLIC FRACTURE_HAVE_OSMESA)
endif()
