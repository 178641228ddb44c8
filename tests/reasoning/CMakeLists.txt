file(GLOB HTAMP_REASONING_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(reasoning_test ${HTAMP_REASONING_TEST_SOURCES})
target_link_libraries(reasoning_test PRIVATE htamp_reasoning htamp_script htamp_sim GTest::gtest_main)
gtest_discover_tests(reasoning_test DISCOVERY_TIMEOUT 30)
