# collide: contact forces. Depends on sim's mesh and state types, FCL and Eigen.
file(GLOB COLLIDE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fracture_collide STATIC ${COLLIDE_SOURCES})
target_include_directories(fracture_collide PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fracture_collide PUBLIC fracture_sim fcl Eigen3::Eigen)
