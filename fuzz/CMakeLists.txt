# libFuzzer targets for the four input loaders (HTAMP_FUZZ=ON, clang; tools/fuzz.sh builds and runs them).
# Every library in this build carries the sanitizers and fuzzer coverage (top-level CMakeLists.txt).
# The plan and experiment loaders use nothing else of their layers, whose libraries link MuJoCo, OMPL and
# the planner: their own sources are compiled into the targets instead.
set(HTAMP_SRC ${PROJECT_SOURCE_DIR}/src)

add_executable(fuzz_pddl pddl_fuzz.cpp)
target_link_libraries(fuzz_pddl PRIVATE htamp_pddl)

add_executable(fuzz_problem_yaml problem_yaml_fuzz.cpp)
target_link_libraries(fuzz_problem_yaml PRIVATE htamp_scene)

add_executable(fuzz_plan_json plan_json_fuzz.cpp ${HTAMP_SRC}/plan/plan_json.cpp ${HTAMP_SRC}/plan/plan.cpp)
target_link_libraries(fuzz_plan_json PRIVATE htamp_core nlohmann_json::nlohmann_json)

add_executable(fuzz_experiment experiment_fuzz.cpp ${HTAMP_SRC}/harness/experiment.cpp
               ${HTAMP_SRC}/baselines/planner_names.cpp)
target_link_libraries(fuzz_experiment PRIVATE htamp_core)

set(HTAMP_FUZZ_TARGETS fuzz_pddl fuzz_problem_yaml fuzz_plan_json fuzz_experiment)
foreach(t IN LISTS HTAMP_FUZZ_TARGETS)
  target_include_directories(${t} PRIVATE ${HTAMP_SRC})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()

# A short run of each target over its seed corpus (label "fuzz": ctest -L fuzz in the fuzz build).
foreach(name IN ITEMS pddl problem_yaml plan_json experiment)
  add_test(NAME fuzz.${name}
           COMMAND fuzz_${name} -max_total_time=${HTAMP_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 ${PROJECT_SOURCE_DIR}/fuzz/corpus/${name})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
