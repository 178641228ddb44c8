# harness: experiment configs (YAML), sweeps of HTAMP over the paper's problems with execution in MuJoCo
# (one process per run, limits, resume, shards and Slurm scripts), the runs files (CSV, JSON lines), the
# manifest, and the reports beside the paper's Tables 1 and 2 with their figures.
add_library(htamp_harness STATIC
  experiment.cpp csv.cpp run_record.cpp paper_results.cpp report.cpp report_files.cpp child_process.cpp
  runs_folder.cpp progress.cpp manifest.cpp first_failing_step.cpp slurm_script.cpp sweep.cpp witnessed_clutter.cpp)
target_include_directories(htamp_harness PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(htamp_harness PUBLIC htamp_baselines htamp_tamp htamp_render htamp_sim htamp_script htamp_scene htamp_geometry htamp_core
                      nlohmann_json::nlohmann_json)
target_compile_definitions(htamp_harness PRIVATE HTAMP_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
