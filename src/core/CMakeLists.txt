add_library(htamp_core STATIC error.cpp)
target_include_directories(htamp_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
