# The htamp command's own behaviour: argument checks and exit codes, on the built binary, and the
# exception-to-exit-code mapping of main on its own.
add_executable(cli_exit_status_test exit_status_test.cpp ${PROJECT_SOURCE_DIR}/src/cli/exit_status.cpp)
target_include_directories(cli_exit_status_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cli_exit_status_test PRIVATE htamp_core CLI11::CLI11 GTest::gtest_main)
gtest_discover_tests(cli_exit_status_test)

if(TARGET htamp)
  add_executable(cli_arguments_test arguments_test.cpp)
  target_link_libraries(cli_arguments_test PRIVATE GTest::gtest_main)
  target_compile_definitions(cli_arguments_test PRIVATE HTAMP_BINARY="$<TARGET_FILE:htamp>"
                             HTAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(cli_arguments_test htamp)
  gtest_discover_tests(cli_arguments_test DISCOVERY_TIMEOUT 30)
endif()
