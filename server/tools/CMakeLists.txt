# Binaries: thin main() files that parse flags and wire objects together.
foreach(tool solve reproduce server)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt)
    add_subdirectory(${tool})
  endif()
endforeach()
