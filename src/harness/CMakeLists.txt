# harness: experiment configs (YAML), sweeps of HTAMP over the paper's problems with execution in MuJoCo,
# the runs file (CSV) and the reports beside the paper's Tables 1 and 2.
add_library(htamp_harness STATIC experiment.cpp run_record.cpp paper_results.cpp report.cpp sweep.cpp)
target_include_directories(htamp_harness PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(htamp_harness PUBLIC htamp_tamp htamp_sim htamp_scene htamp_geometry htamp_core)
