file(GLOB HTAMP_TAMP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER HTAMP_TAMP_TEST_SOURCES EXCLUDE REGEX "(cli|heavy)_test\\.cpp$")
add_executable(tamp_test ${HTAMP_TAMP_TEST_SOURCES})
target_link_libraries(tamp_test PRIVATE htamp_tamp htamp_script htamp_sim htamp_harness GTest::gtest_main)
gtest_discover_tests(tamp_test DISCOVERY_TIMEOUT 30)

if(TARGET htamp)
  add_executable(tamp_cli_test cli_test.cpp)
  target_link_libraries(tamp_cli_test PRIVATE htamp_tamp htamp_script htamp_sim GTest::gtest_main)
  target_compile_definitions(tamp_cli_test PRIVATE HTAMP_BINARY="$<TARGET_FILE:htamp>")
  add_dependencies(tamp_cli_test htamp)
  gtest_discover_tests(tamp_cli_test DISCOVERY_TIMEOUT 30)
endif()

# Heavy: the 20-seed pick-and-place sweep in physics (ctest -L heavy).
add_executable(tamp_heavy_test heavy_test.cpp)
target_link_libraries(tamp_heavy_test PRIVATE htamp_tamp htamp_script htamp_sim GTest::gtest_main)
gtest_discover_tests(tamp_heavy_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS heavy)

# Heavy: the clutter sweep's witnesses (N = 15 .. 40) run in MuJoCo (ctest -L heavy).
add_executable(tamp_witness_heavy_test clutter_witness_heavy_test.cpp)
target_link_libraries(tamp_witness_heavy_test PRIVATE htamp_tamp htamp_script htamp_sim htamp_harness GTest::gtest_main)
gtest_discover_tests(tamp_witness_heavy_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS heavy TIMEOUT 7200)
