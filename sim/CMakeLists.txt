# sim: the physics. Depends on Eigen and TBB only (DESIGN.md).
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fracture_sim STATIC ${SIM_SOURCES})
target_include_directories(fracture_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fracture_sim PUBLIC Eigen3::Eigen TBB::tbb)
