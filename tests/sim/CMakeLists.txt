file(GLOB HTAMP_SIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(sim_test ${HTAMP_SIM_TEST_SOURCES})
target_link_libraries(sim_test PRIVATE htamp_sim GTest::gtest_main)
gtest_discover_tests(sim_test DISCOVERY_TIMEOUT 30)
