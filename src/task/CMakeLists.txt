# Ground task, normalization and grounding, FF heuristic (relaxed planning graph), searches (EHC,
# greedy best-first), plan validator. Depends on the pddl layer for the lifted task.
add_library(htamp_task STATIC
  task.cpp
  grounding.cpp
  successor.cpp
  relaxed_planning_graph.cpp
  ff_heuristic.cpp
  checked_heuristic.cpp
  search.cpp
  state_registry.cpp
  enforced_hill_climbing.cpp
  best_first_search.cpp
  goal_agenda.cpp
  landmarks.cpp
  relaxed_exploration.cpp
  mutexes.cpp
  h2_pruning.cpp
  pattern_dead_ends.cpp
  reasonable_orderings.cpp
  ff_planner.cpp
  plan_validator.cpp
  plan_loops.cpp
  solve.cpp)
target_link_libraries(htamp_task PUBLIC htamp_pddl htamp_core)
target_include_directories(htamp_task PUBLIC ${PROJECT_SOURCE_DIR}/src)
