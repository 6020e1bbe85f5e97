# One GoogleTest executable per library folder, named test_<folder>, plus test_end_to_end
# for whole runs; each test is registered with ctest through gtest_discover_tests.
function(fracture_test_folder folder)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(srcs)
    add_executable(test_${folder} ${srcs})
    target_link_libraries(test_${folder} PRIVATE ${ARGN} GTest::gtest_main)
    target_include_directories(test_${folder} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(test_${folder} PRIVATE
      FRACTURE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      FRACTURE_BINARY="$<TARGET_FILE:fracture>")
    gtest_discover_tests(test_${folder} DISCOVERY_TIMEOUT 120
      WORKING_DIRECTORY ${PROJECT_BINARY_DIR} PROPERTIES TIMEOUT 600)
  endif()
endfunction()

fracture_test_folder(sim fracture_sim)
fracture_test_folder(collide fracture_collide)
fracture_test_folder(render fracture_render)
fracture_test_folder(app fracture_app)
# Whole runs and whole scenes (the regression scene, the stability suite, the paper's and
# the artists' scenes through the command line), which check no single source.
fracture_test_folder(end_to_end fracture_app)

# `cmake --install` puts a working executable in PREFIX/bin (into a folder of the build).
add_test(NAME Install.PutsTheExecutableInBin
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${PROJECT_BINARY_DIR}/install-test)
set_tests_properties(Install.PutsTheExecutableInBin PROPERTIES FIXTURES_SETUP installed)
add_test(NAME Install.InstalledExecutableRuns COMMAND ${PROJECT_BINARY_DIR}/install-test/bin/fracture --version)
set_tests_properties(Install.InstalledExecutableRuns PROPERTIES FIXTURES_REQUIRED installed
  PASS_REGULAR_EXPRESSION "${PROJECT_VERSION}")
# The rooms of app/ depend downward only (docs/design.md, Dependency rules).
add_test(NAME app_room_dependencies
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/app/room_dependencies.cmake)
# Each test file is named for the source it checks (tests/test_layout.py).
add_test(NAME test_layout COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_layout.py ${PROJECT_SOURCE_DIR})
# No function in app/ over 80 lines (issue 20).
add_test(NAME app_function_lengths
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/app/function_lengths.py --max 80 ${PROJECT_SOURCE_DIR}/app)
