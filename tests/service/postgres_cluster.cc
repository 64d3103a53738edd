#include "postgres_cluster.h"

#include <fcntl.h>
#include <libpq-fe.h>
#include <pwd.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>

namespace swingplate::testing {
namespace {

constexpr const char* kRole = "swingplate";
constexpr const char* kPort = "5432";  // only names the socket file: no TCP

// Debian's server binaries: /usr/lib/postgresql/<version>/bin, newest first.
std::string FindBinaries() {
  std::error_code ec;
  std::string best;
  for (const auto& entry : std::filesystem::directory_iterator("/usr/lib/postgresql", ec)) {
    const std::string bin = entry.path().string() + "/bin";
    if (std::filesystem::exists(bin + "/initdb") && std::filesystem::exists(bin + "/pg_ctl") &&
        bin > best) {
      best = bin;
    }
  }
  return best;
}

std::string RandomHex(int chars) {
  std::random_device rd;
  std::string out;
  for (int i = 0; i < chars; ++i) out += "0123456789abcdef"[rd() % 16];
  return out;
}

// Percent-encodes a socket directory for the host part of a URI.
std::string EncodedPath(const std::string& path) {
  std::string out;
  for (char c : path) out += c == '/' ? std::string("%2F") : std::string(1, c);
  return out;
}

}  // namespace

std::string StoreName(const ::testing::TestParamInfo<StoreKind>& info) {
  return info.param == StoreKind::kSqlite ? "Sqlite" : "Postgres";
}

void PrintTo(StoreKind kind, std::ostream* os) {
  *os << (kind == StoreKind::kSqlite ? "Sqlite" : "Postgres");
}

PostgresCluster* PostgresCluster::Shared() {
  static PostgresCluster* cluster = [] {
    std::unique_ptr<PostgresCluster> c(new PostgresCluster());
    if (!c->Init()) return static_cast<PostgresCluster*>(nullptr);
    // Stopped and removed at exit (the static's destructor would run too
    // late for gtest's report, and not at all for a leaked pointer).
    PostgresCluster* raw = c.release();
    std::atexit([] { delete Shared(); });
    return raw;
  }();
  return cluster;
}

bool PostgresCluster::Init() {
  bin_ = FindBinaries();
  if (bin_.empty()) {
    if (std::getenv("SWINGPLATE_SKIP_POSTGRES") == nullptr) {
      ADD_FAILURE() << "no PostgreSQL server binaries under /usr/lib/postgresql (scripts/setup.sh "
                       "installs postgresql-15); set SWINGPLATE_SKIP_POSTGRES=1 to skip";
    }
    return false;
  }
  char pattern[] = "/tmp/swingplate-pg-XXXXXX";
  if (mkdtemp(pattern) == nullptr) return false;
  dir_ = pattern;
  password_ = RandomHex(24);
  const std::string pwfile = dir_ + "/pw";
  std::ofstream(pwfile) << password_ << "\n";
  if (geteuid() == 0) {
    const passwd* pg = getpwnam("postgres");
    if (pg == nullptr) {
      ADD_FAILURE() << "running as root, and there is no `postgres` user to run PostgreSQL as";
      return false;
    }
    if (chown(dir_.c_str(), pg->pw_uid, pg->pw_gid) != 0 ||
        chown(pwfile.c_str(), pg->pw_uid, pg->pw_gid) != 0) {
      ADD_FAILURE() << "cannot hand " << dir_ << " to the postgres user";
      return false;
    }
  }
  if (!Run("initdb", {"-D", dir_ + "/data", "-U", kRole, "--pwfile=" + pwfile,
                      "--auth=scram-sha-256", "--no-sync", "-E", "UTF8", "--locale=C.UTF-8"})) {
    return false;
  }
  return Start();
}

PostgresCluster::~PostgresCluster() {
  Stop();
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

bool PostgresCluster::Start() {
  const std::string options = "-c listen_addresses='' -k " + dir_ + " -p " + kPort +
                              " -c fsync=off -c full_page_writes=off"
                              " -c max_connections=60";
  running_ = Run("pg_ctl", {"-D", dir_ + "/data", "-l", dir_ + "/log", "-w", "-t", "60", "-o",
                            options, "start"});
  return running_;
}

bool PostgresCluster::Stop() {
  if (!running_) return true;
  running_ = !Run("pg_ctl", {"-D", dir_ + "/data", "-m", "immediate", "-w", "stop"});
  return !running_;
}

bool PostgresCluster::Run(const std::string& program, std::vector<std::string> args) const {
  std::vector<std::string> all;
  if (geteuid() == 0) all = {"/usr/sbin/runuser", "-u", "postgres", "--"};
  all.push_back(bin_ + "/" + program);
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string out_path = dir_ + "/" + program + ".out";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  // runuser keeps the working directory, which `postgres` may not enter.
  posix_spawn_file_actions_addchdir_np(&actions, dir_.c_str());
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (spawned == 0) waitpid(pid, &status, 0);
  if (spawned == 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  std::ifstream in(out_path);
  const std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ADD_FAILURE() << program << " failed: " << output;
  return false;
}

std::string PostgresCluster::Uri(const std::string& database, bool with_password) const {
  return std::string("postgresql://") + kRole + (with_password ? ":" + password_ : "") + "@" +
         EncodedPath(dir_) + ":" + kPort + "/" + database;
}

std::string PostgresCluster::NewDatabase() {
  const std::string name = "test_" + std::to_string(++databases_);
  if (Exec(Uri("postgres"), "CREATE DATABASE " + name) < 0) return "";
  return Uri(name);
}

int PostgresCluster::Exec(const std::string& uri, const std::string& sql,
                          const std::string& param) {
  PGconn* conn = PQconnectdb(uri.c_str());
  int changed = -1;
  if (PQstatus(conn) != CONNECTION_OK) {
    ADD_FAILURE() << "cannot connect to the test database: " << PQerrorMessage(conn);
  } else {
    const char* values[] = {param.data()};
    const int lengths[] = {static_cast<int>(param.size())};
    const int formats[] = {1};
    const bool with_param = sql.find("$1") != std::string::npos;
    PGresult* r =
        PQexecParams(conn, sql.c_str(), with_param ? 1 : 0, nullptr, values, lengths, formats, 0);
    if (PQresultStatus(r) == PGRES_COMMAND_OK || PQresultStatus(r) == PGRES_TUPLES_OK) {
      changed = std::atoi(PQcmdTuples(r));
    } else {
      ADD_FAILURE() << sql << ": " << PQresultErrorMessage(r);
    }
    PQclear(r);
  }
  PQfinish(conn);
  return changed;
}

std::string JobDatabase(StoreKind kind, const std::string& sqlite_path) {
  if (kind == StoreKind::kSqlite) return sqlite_path;
  PostgresCluster* cluster = PostgresCluster::Shared();
  return cluster != nullptr ? cluster->NewDatabase() : "";
}

std::unique_ptr<InProcessServer> ServerOnStore(StoreKind kind, service::ServerOptions options) {
  options.db_path = JobDatabase(kind, "");
  if (kind == StoreKind::kPostgres && options.db_path.empty()) return nullptr;
  return std::make_unique<InProcessServer>(options);
}

}  // namespace swingplate::testing
