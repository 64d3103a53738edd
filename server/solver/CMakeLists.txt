# The solver: the swinging-plate model, pure C++ and Eigen (no gRPC, no protobuf).
add_library(swingplate_solver STATIC
  channels.cc
  dynamics.cc
  equilibrium.cc
  friction.cc
  holding.cc
  equations_of_motion.cc
  integrators.cc
  kinematics.cc
  member_force_analysis.cc
  parameters.cc
  sample_selection.cc
  scenario.cc
  simulation.cc
  work_bound.cc
)
target_include_directories(swingplate_solver PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
                                                $<INSTALL_INTERFACE:include/swingplate>)
target_link_libraries(swingplate_solver PUBLIC Eigen3::Eigen swingplate_status PRIVATE swingplate_text)
# errno is never read: let sqrt/sin/cos compile without their errno paths.
target_compile_options(swingplate_solver PRIVATE ${SWINGPLATE_WARNINGS} -fno-math-errno)
