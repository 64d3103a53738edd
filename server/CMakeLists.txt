add_subdirectory(solver)
foreach(part reproduction convert service tools)
  add_subdirectory(${part})
endforeach()
