# render: pictures. Triangle meshes with tags in, PNG out. Knows nothing of sim.
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fracture_render STATIC ${RENDER_SOURCES})
target_include_directories(fracture_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fracture_render PUBLIC Eigen3::Eigen PNG::PNG TBB::tbb)
