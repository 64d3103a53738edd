foreach(part cpp python dashboard)
  add_subdirectory(${part})
endforeach()
