# Code shared by the server's tools and the clients that depends on neither the
# solver nor gRPC: the paper's reported figures and the comparison report.
add_subdirectory(paper)
