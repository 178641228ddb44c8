file(GLOB HTAMP_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(render_test ${HTAMP_RENDER_TEST_SOURCES})
target_link_libraries(render_test PRIVATE htamp_render htamp_sim GTest::gtest_main)
gtest_discover_tests(render_test DISCOVERY_TIMEOUT 30)
