# swingplate-reproduce: recomputes every figure the paper reports (local, no network).
add_executable(swingplate-reproduce main.cc)
target_link_libraries(swingplate-reproduce PRIVATE swingplate_reproduction)
target_compile_options(swingplate-reproduce PRIVATE ${SWINGPLATE_WARNINGS})
# Installed by cmake/SwingplateInstall.cmake with the other programs.
install(FILES plot_figure4.py DESTINATION share/swingplate COMPONENT programs)
# The plotting script next to the binary, so the tool finds it in the build tree.
configure_file(plot_figure4.py ${CMAKE_CURRENT_BINARY_DIR}/plot_figure4.py COPYONLY)
