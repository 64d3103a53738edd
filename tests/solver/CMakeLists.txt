# Solver tests: physics checks of the pure C++ library (no gRPC).
add_executable(solver_test
  kinematics_test.cc
  dynamics_test.cc
  friction_test.cc
  energy_test.cc
  equilibrium_test.cc
  member_force_analysis_test.cc
  sample_selection_test.cc
  simulation_test.cc
  step_budget_test.cc
  cancel_within_step_test.cc
  paper_reproduction_test.cc
  friction_law_test.cc
  stick_slip_test.cc
)
target_link_libraries(solver_test PRIVATE swingplate_solver swingplate_reproduction GTest::gtest_main)
target_compile_options(solver_test PRIVATE ${SWINGPLATE_WARNINGS})
gtest_discover_tests(solver_test DISCOVERY_TIMEOUT 60)

# Allocation counting replaces the global operator new: its own binary.
add_executable(solver_allocation_test allocation_test.cc)
target_link_libraries(solver_allocation_test PRIVATE swingplate_solver GTest::gtest_main)
target_compile_options(solver_allocation_test PRIVATE ${SWINGPLATE_WARNINGS})
gtest_discover_tests(solver_allocation_test DISCOVERY_TIMEOUT 60)

# The reproduce tool end to end (paper figures within docs/model.md's agreement).
add_test(NAME reproduce_tool COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_tool_test.py
         $<TARGET_FILE:swingplate-reproduce>)
set_tests_properties(reproduce_tool PROPERTIES TIMEOUT 300)
