# install() rules: the binaries, and the solver library as a CMake package.
#
# A downstream project links the solver (C++ and Eigen only) with
#   find_package(swingplate 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE swingplate::solver)
# and includes "solver/simulation.h" (headers under include/swingplate/).
# tests/install builds such a consumer against `cmake --install` output.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SWINGPLATE_INCLUDE_DIR ${CMAKE_INSTALL_INCLUDEDIR}/swingplate)
set(SWINGPLATE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/swingplate)

set_target_properties(swingplate_solver PROPERTIES EXPORT_NAME solver)
set_target_properties(swingplate_status PROPERTIES EXPORT_NAME status)
set_target_properties(swingplate_text PROPERTIES EXPORT_NAME text)
install(TARGETS swingplate_solver swingplate_status swingplate_text
        EXPORT swingplateTargets COMPONENT solver
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/server/solver/ DESTINATION ${SWINGPLATE_INCLUDE_DIR}/solver
        COMPONENT solver FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/common/status/ DESTINATION ${SWINGPLATE_INCLUDE_DIR}/status
        COMPONENT solver FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/common/text/ DESTINATION ${SWINGPLATE_INCLUDE_DIR}/text
        COMPONENT solver FILES_MATCHING PATTERN "*.h")
install(EXPORT swingplateTargets NAMESPACE swingplate:: DESTINATION ${SWINGPLATE_CMAKE_DIR}
        COMPONENT solver)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/swingplateConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/swingplateConfig.cmake INSTALL_DESTINATION ${SWINGPLATE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/swingplateConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/swingplateConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/swingplateConfigVersion.cmake
        DESTINATION ${SWINGPLATE_CMAKE_DIR} COMPONENT solver)

# The programs (component "programs"; the Docker image installs these).
set(_programs swingplate-reproduce)
if(NOT SWINGPLATE_SOLVER_ONLY)
  list(APPEND _programs swingplate-server swingplate swingplate-solve swingplate-dashboard)
endif()
install(TARGETS ${_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT programs)
