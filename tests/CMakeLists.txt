include(GoogleTest)
# One GoogleTest executable per layer; each folder registers its own.
foreach(layer runtime model sim spec lmi observer tuning codegen cli verify reliability examples target)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
