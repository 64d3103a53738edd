# Binaries: thin main() files that parse flags and wire objects together.
foreach(tool solve reproduce server)
  add_subdirectory(${tool})
endforeach()
