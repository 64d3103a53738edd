// A throwaway PostgreSQL cluster for tests: initdb + pg_ctl from Debian's
// postgresql-15 (scripts/setup.sh installs it) in a fresh directory under
// /tmp, listening only on a Unix socket in that directory (no port to
// collide), password authentication (scram-sha-256) for a role with a random
// password, fsync off (a committed transaction survives a crash of the
// database server, Stop(), not one of the machine). Run as the unprivileged `postgres` user when
// the test runs as root (CI does; PostgreSQL refuses to run as root). Stopped and removed when the
// test process exits.
//
// Each test takes its own database (NewDatabase()), so tests sharing a
// cluster do not see each other's jobs.
//
// Without PostgreSQL binaries the tests that need them fail, unless
// SWINGPLATE_SKIP_POSTGRES=1 is set (for a machine without the packages):
// then they are skipped. scripts/test.sh never sets it.
//
// Thread safety: Shared() and NewDatabase() from test threads, one at a time.
#pragma once

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "service_test_support.h"

namespace swingplate::testing {

// The job stores the job tests run against.
enum class StoreKind { kSqlite, kPostgres };
std::string StoreName(const ::testing::TestParamInfo<StoreKind>& info);
void PrintTo(StoreKind kind, std::ostream* os);  // for gtest: "Sqlite", "Postgres"

class PostgresCluster {
 public:
  // The process's cluster, started at the first call; nullptr (with a test
  // failure, or silently under SWINGPLATE_SKIP_POSTGRES) when it cannot start.
  static PostgresCluster* Shared();
  ~PostgresCluster();

  // A new, empty database; its URI, password included.
  std::string NewDatabase();
  // The URI of `database` with the password (or without, for `with_password` false).
  std::string Uri(const std::string& database, bool with_password = true) const;
  const std::string& password() const { return password_; }
  // Runs `sql` on the database at `uri` with $1 = `param` (bytes), as another
  // client would; the number of rows it changed (-1 on an error, which is
  // reported as a test failure).
  static int Exec(const std::string& uri, const std::string& sql, const std::string& param = "");

  // Stops the database server (immediate: as a crash) and starts it again.
  bool Stop();
  bool Start();

 private:
  PostgresCluster() = default;
  bool Init();
  // Runs a PostgreSQL program (as `postgres` when root); false, with its
  // output as a test failure, if it fails.
  bool Run(const std::string& program, std::vector<std::string> args) const;

  std::string bin_;  // the directory of initdb and pg_ctl
  std::string dir_;  // data/, the socket, the log
  std::string password_;
  int databases_ = 0;
  bool running_ = false;
};

// What a job test passes as --db for `kind`: `sqlite_path` for SQLite, a new
// database's URI for PostgreSQL ("" when the cluster is unavailable: the
// test skips, or has already failed).
std::string JobDatabase(StoreKind kind, const std::string& sqlite_path);

// An in-process server with `options` on a fresh job database of `kind`
// (SQLite: the server's own file, as InProcessServer makes it); nullptr when
// the PostgreSQL cluster is unavailable (skip the test).
std::unique_ptr<InProcessServer> ServerOnStore(StoreKind kind, service::ServerOptions options);

}  // namespace swingplate::testing
