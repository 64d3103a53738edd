# Mutex, MutexLock, CondVar with clang's thread-safety annotations (header only).
add_library(swingplate_sync INTERFACE)
target_include_directories(swingplate_sync INTERFACE ${PROJECT_SOURCE_DIR}/common)
