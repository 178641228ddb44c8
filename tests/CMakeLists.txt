# Each layer's tests live in tests/<layer>/ with their own CMakeLists.txt.
# Fast tests carry no label; heavy sweeps carry the label "heavy" (ctest -L heavy),
# benchmarks are separate executables named bench_* and are not CTest tests.
include(GoogleTest)
foreach(layer IN ITEMS cli ${HTAMP_LAYERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
