file(GLOB HTAMP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(htamp ${HTAMP_CLI_SOURCES})
target_link_libraries(htamp PRIVATE ${HTAMP_LAYER_TARGETS} CLI11::CLI11)
target_include_directories(htamp PRIVATE ${PROJECT_SOURCE_DIR}/src)
