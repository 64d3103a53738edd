// FileLock: an exclusive advisory lock (flock) on a sidecar file, held until
// the FileLock is destroyed, so that one process at a time owns a resource
// named by a path (the SQLite job database: "<db>.lock"). The lock file keeps
// the owner's process id, so a refused process can say who holds it. The
// kernel drops the lock when its holder exits, even after kill -9, so no
// stale lock survives a crash.
//
// Thread safety: a FileLock is not shared between threads; Acquire() may be
// called from any thread.
#pragma once

#include <memory>
#include <string>

#include "status/status.h"

namespace swingplate::service {

class FileLock {
 public:
  // Creates `path` if needed and locks it without waiting. FailedPrecondition
  // naming the holder's process id when another process (or another FileLock
  // of this process) holds it.
  static Result<std::unique_ptr<FileLock>> Acquire(const std::string& path);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  explicit FileLock(int fd) : fd_(fd) {}
  int fd_;
};

}  // namespace swingplate::service
