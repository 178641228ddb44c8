add_library(htamp_core STATIC deadline.cpp error.cpp file.cpp statistics.cpp yaml_reader.cpp)
target_include_directories(htamp_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(htamp_core PUBLIC yaml-cpp)
