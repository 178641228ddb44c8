file(GLOB HTAMP_SIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# cli_test runs the htamp executable, so it exists only where that target does.
list(FILTER HTAMP_SIM_TEST_SOURCES EXCLUDE REGEX "cli_test\\.cpp$")
add_executable(sim_test ${HTAMP_SIM_TEST_SOURCES})
target_link_libraries(sim_test PRIVATE htamp_sim htamp_script GTest::gtest_main)
gtest_discover_tests(sim_test DISCOVERY_TIMEOUT 30)

if(TARGET htamp)
  add_executable(sim_cli_test cli_test.cpp)
  target_link_libraries(sim_cli_test PRIVATE htamp_sim htamp_script htamp_render GTest::gtest_main)
  target_compile_definitions(sim_cli_test PRIVATE HTAMP_BINARY="$<TARGET_FILE:htamp>")
  add_dependencies(sim_cli_test htamp)
  gtest_discover_tests(sim_cli_test DISCOVERY_TIMEOUT 30)
endif()

# Heavy: the 20-seed pick-and-place sweep (ctest -L heavy).
add_executable(sim_heavy_test pick_place_sweep.cpp)
target_link_libraries(sim_heavy_test PRIVATE htamp_sim htamp_script GTest::gtest_main)
gtest_discover_tests(sim_heavy_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS heavy)
