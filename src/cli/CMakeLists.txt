file(GLOB HTAMP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(Threads REQUIRED)  # the heartbeat's thread
add_executable(htamp ${HTAMP_CLI_SOURCES})
target_link_libraries(htamp PRIVATE ${HTAMP_LAYER_TARGETS} CLI11::CLI11 Threads::Threads)
target_include_directories(htamp PRIVATE ${PROJECT_SOURCE_DIR}/src)
