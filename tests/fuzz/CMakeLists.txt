# libFuzzer targets, one per loader (FRACTURE_FUZZ=ON with clang; the top-level
# CMakeLists adds coverage and the sanitizers to everything). run_fuzzers.sh builds
# and runs them; fuzz_entry.hpp says what an input means to each.
foreach(target fuzz_scene fuzz_msh fuzz_tetgen fuzz_world fuzz_cli)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE fracture_app)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${target} PRIVATE FRACTURE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
