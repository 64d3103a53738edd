# Code shared by the server's libraries, its tools and the clients that depends
# on neither the solver nor gRPC: the error values, the paper's reported figures
# and the comparison report. Include root: common/ ("status/status.h").
add_subdirectory(status)
add_subdirectory(paper)
