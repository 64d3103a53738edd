# Code shared by the server's libraries, its tools and the clients that depends
# on neither the solver nor gRPC: the error values, bounded excerpts of client
# text, the paper's reported figures and the comparison report, the annotated
# mutex (sync/).
# Include root: common/ ("status/status.h", "text/excerpt.h", "paper/...").
add_subdirectory(status)
add_subdirectory(text)
add_subdirectory(sync)
add_subdirectory(paper)
if(NOT SWINGPLATE_SOLVER_ONLY)  # protobuf is not searched for in that build
  add_subdirectory(field_text)
endif()
