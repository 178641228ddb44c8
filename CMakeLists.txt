cmake_minimum_required(VERSION 3.20)
project(htamp VERSION 0.1 LANGUAGES C CXX)

# htamp: combined heuristic task and motion planning for the bimanual ABB YuMi,
# with a MuJoCo physics-in-the-loop benchmark harness.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HTAMP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HTAMP_WERROR "Treat warnings as errors" OFF)

add_compile_options(-Wall -Wextra)
if(HTAMP_WERROR)
  add_compile_options(-Werror)
endif()
if(HTAMP_SANITIZE)
  # Undefined behaviour stops the program (a test fails) instead of printing a line and going on.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets (fuzz/), clang only: every library gets the fuzzer's coverage instrumentation.
option(HTAMP_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang and HTAMP_SANITIZE)" OFF)
set(HTAMP_FUZZ_SECONDS 5 CACHE STRING "Seconds per fuzz target in the CTest label 'fuzz'")
if(HTAMP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HTAMP_FUZZ needs clang (tools/fuzz.sh configures it)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Output binaries at the top of the build tree: build/htamp, build/<test>.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

# Paths the product and tests use to find the repository's data (model, domains).
set(HTAMP_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(HTAMP_SHARED_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shared)
add_compile_definitions(
  HTAMP_SOURCE_DIR="${HTAMP_SOURCE_DIR}"
  HTAMP_SHARED_DIR="${HTAMP_SHARED_DIR}")

# Architectural layers under src/, in dependency order: a layer may use only those before it.
#   core      errors with file:line, seeded random numbers — what every layer shares
#   pddl      PDDL lexer/parser and the lifted task (domain, problem)
#   task      normalization, grounding, FF heuristic and search (EHC, GBFS), validator
#   geometry  YuMi model from URDF, forward/inverse kinematics
#   collision FCL world: robot links, fixed obstacles, movable and attached objects
#   motion    OMPL RRT-Connect per arm, shortcutting, time parameterization
#   scene     problem files (YAML), generators for the paper's problems
#   sim       MuJoCo scene builder, plan executor, physics verdict
#   render    OSMesa offscreen rendering, PNG/video/contact sheet
#   reasoning, tamp  relaxed geometric reasoning; the HTAMP planner
#   baselines the paper's comparison planners Ap1 and Ap2
#   harness   experiment sweeps and reports
set(HTAMP_LAYERS core pddl task geometry collision motion scene plan script sim render reasoning tamp baselines harness)

enable_testing()
add_subdirectory(src)
add_subdirectory(tests)
if(HTAMP_FUZZ)
  add_subdirectory(fuzz)
endif()
