# sim: the physics. Depends on Eigen and TBB only (docs/design.md, Dependency rules).
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fracture_sim STATIC ${SIM_SOURCES})
target_include_directories(fracture_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fracture_sim PUBLIC Eigen3::Eigen TBB::tbb)
# The screen's lane loop takes square roots and minima: without errno to set and with
# both sides of a min evaluated (no trap to avoid), GCC 12 vectorizes it. Neither flag
# changes a value (sqrt is correctly rounded either way; no reassociation).
set_source_files_properties(separation_bound.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
# The same for the blocked force split's Jacobi lanes (square roots, divisions, selects).
set_source_files_properties(blocked_force_split.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
