# One static library per architectural layer. A layer's folder owns its CMakeLists.txt;
# HTAMP_LAYERS (top-level CMakeLists.txt) is the dependency order: a layer may use only those before it.
set(HTAMP_LAYER_TARGETS "")
foreach(layer IN LISTS HTAMP_LAYERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
    list(APPEND HTAMP_LAYER_TARGETS htamp_${layer})
  endif()
endforeach()
set(HTAMP_LAYER_TARGETS ${HTAMP_LAYER_TARGETS} PARENT_SCOPE)
add_subdirectory(cli)
