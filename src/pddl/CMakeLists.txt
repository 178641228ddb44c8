# PDDL reader: s-expressions, then the lifted domain and problem (see parser.h for the fragment).
add_library(htamp_pddl STATIC sexpr.cpp parser.cpp)
target_link_libraries(htamp_pddl PUBLIC htamp_core)
target_include_directories(htamp_pddl PUBLIC ${PROJECT_SOURCE_DIR}/src)
