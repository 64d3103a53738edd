// swingplate-server: parses flags into ServerOptions, starts the server
// (service/server.h), prints "LISTENING <port>" on stdout, and on SIGTERM or
// SIGINT reports NOT_SERVING, keeps serving for --drain-delay seconds, drains
// within --grace seconds and exits 0.
#include <malloc.h>
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "service/call_log.h"
#include "service/server.h"

namespace {

// glibc returns freed memory to the OS eagerly; streaming allocates and frees
// large message buffers all the time, and trimming made it slow and erratic
// (docs/toolchain.md section 4).
void TuneMalloc() {
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 8 << 20);
}

// SIGTERM/SIGINT, whichever thread receives them, are written to a pipe that
// main() reads (the self-pipe trick: only write() in the handler).
int g_signal_pipe[2] = {-1, -1};

void OnSignal(int sig) {
  const unsigned char byte = static_cast<unsigned char>(sig);
  [[maybe_unused]] ssize_t n = write(g_signal_pipe[1], &byte, 1);
}

bool InstallSignalHandlers() {
  if (pipe(g_signal_pipe) != 0) return false;
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  return sigaction(SIGTERM, &action, nullptr) == 0 && sigaction(SIGINT, &action, nullptr) == 0;
}

int WaitForSignal() {
  unsigned char byte = 0;
  while (read(g_signal_pipe[0], &byte, 1) != 1) {
  }
  return byte;
}

}  // namespace

int main(int argc, char** argv) {
  using swingplate::service::ServerOptions;
  ServerOptions options;
  double grace_s = 10.0;
  double drain_delay_s = 0.0;
  std::string log_level = "info";

  CLI::App app{"swingplate-server: the swinging-plate simulation server (gRPC, swingplate.v1)"};
  app.add_option("--listen", options.listen,
                 "host:port to listen on; port 0 picks a free port (printed as LISTENING <port>); "
                 "the last one given counts. Beyond loopback only with --token-file, "
                 "--tls-client-ca or --allow-unauthenticated")
      ->capture_default_str()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_option("--threads", options.threads,
                 "worker threads for solves (0 = the CPUs this process may use, container CPU "
                 "limit included)")
      ->capture_default_str();
  app.add_option("--db", options.db_path,
                 "where jobs and their results live: a SQLite file (PATH or sqlite:PATH; one "
                 "server per file) or a PostgreSQL database (postgresql://USER@HOST:PORT/DB; the "
                 "password from the URI, PGPASSFILE or --db-password-file)")
      ->capture_default_str();
  app.add_option("--db-password-file", options.db_password_file,
                 "file whose first line is the PostgreSQL password (for a postgresql:// --db)")
      ->check(CLI::ExistingFile);
  app.add_option("--grace", grace_s, "seconds that calls in progress get to finish on SIGTERM")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--drain-delay", drain_delay_s,
                 "seconds to keep serving while reporting NOT_SERVING before draining")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--log-level", log_level, "debug, info, warning, error or off")
      ->capture_default_str();
  double max_connection_age_s = 0.0;
  app.add_option(
         "--max-connection-age", max_connection_age_s,
         "seconds after which a client connection is asked to reconnect (GOAWAY; calls in flight "
         "finish), so long-lived clients spread over new replicas; 0 = never")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--tls-cert", options.tls_cert_file,
                 "PEM certificate chain (enables TLS, with --tls-key)")
      ->check(CLI::ExistingFile);
  app.add_option("--tls-key", options.tls_key_file, "PEM private key")->check(CLI::ExistingFile);
  app.add_option("--tls-client-ca", options.tls_client_ca_file,
                 "PEM CA bundle: clients must present a certificate it verifies; the "
                 "certificate's identity (first SAN, else subject CN) is the principal")
      ->check(CLI::ExistingFile);
  app.add_option("--token-file", options.token_file,
                 "bearer tokens: one 'TOKEN PRINCIPAL [admin]' per line (docs/security.md); "
                 "calls must send 'authorization: Bearer TOKEN'")
      ->check(CLI::ExistingFile);
  app.add_option("--admin", options.admins,
                 "principal that sees and cancels every job (repeatable; also the token file's "
                 "'admin')");
  app.add_flag("--allow-unauthenticated", options.allow_unauthenticated,
               "listen on a non-loopback address without --token-file or --tls-client-ca "
               "(every client may then read and cancel every job)");
  auto& limits = options.limits;
  app.add_option("--max-samples-per-call", limits.max_samples_per_call,
                 "samples one call may stream, and steps one scenario may compute")
      ->capture_default_str();
  app.add_option("--max-simulated-time", limits.max_simulated_time_s,
                 "longest simulated time of a scenario [s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--max-sweep-points", limits.max_sweep_points, "points of one sweep or job")
      ->capture_default_str();
  app.add_option("--max-concurrent-jobs", limits.max_concurrent_jobs,
                 "jobs queued or running at once")
      ->capture_default_str();
  app.add_option("--max-message-bytes", limits.max_message_bytes,
                 "largest message sent or accepted")
      ->capture_default_str()
      ->check(CLI::Range(uint64_t{64} << 10, uint64_t{INT32_MAX}));
  app.add_option("--max-scenarios-per-evaluate", limits.max_scenarios_per_evaluate,
                 "solver runs per Evaluate call (2 more per sensitivity parameter)")
      ->capture_default_str();
  app.add_option("--max-concurrent-streams", limits.max_concurrent_streams,
                 "Simulate, RunSweep and WatchJob streams open at once")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--max-stream-restarts", options.max_stream_restarts,
                 "times a Simulate stream's run restarts from t = 0 for a stalled reader (then "
                 "it waits for the reader on its worker)")
      ->capture_default_str();
  double stall_timeout_s = 30.0;
  app.add_option("--stream-stall-timeout", stall_timeout_s,
                 "seconds a Simulate stream waits for a reader that takes nothing, after its "
                 "restarts, before it fails with RESOURCE_EXHAUSTED")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--max-job-bytes", limits.max_job_bytes,
                 "bytes one job may store (its results and histories; SubmitJob checks the "
                 "job's bound first)")
      ->capture_default_str();
  app.add_option("--max-stored-job-bytes", limits.max_stored_job_bytes,
                 "bytes all jobs in the job database may take together")
      ->capture_default_str();
  app.add_option("--max-job-wall-time", limits.max_job_wall_s,
                 "seconds a job may run (across restarts); beyond it the job ends FAILED, its "
                 "finished points kept")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--job-retention-s", options.job_retention.max_age_s,
                 "finished jobs older than this many seconds are removed (0 = kept)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--job-retention-bytes", options.job_retention.max_bytes,
                 "while the job database holds more, the earliest finished jobs are removed "
                 "(0 = no limit)")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help is 0; every usage error is 2
  }

  auto level = swingplate::service::ParseLogLevel(log_level);
  if (!level.ok()) {
    std::cerr << "--log-level: " << level.status().rule() << "\n";
    return 2;
  }
  swingplate::service::SetLogLevel(*level);
  TuneMalloc();
  options.max_connection_age =
      std::chrono::milliseconds(static_cast<long>(max_connection_age_s * 1000));
  options.stream_stall_timeout =
      std::chrono::milliseconds(static_cast<long>(stall_timeout_s * 1000));

  if (!InstallSignalHandlers()) {
    std::cerr << "swingplate-server: cannot install signal handlers\n";
    return 1;
  }
  auto server = swingplate::service::SwingplateServer::Start(options);
  if (!server.ok()) {
    std::cerr << "swingplate-server: " << server.status().message() << "\n";
    return 1;
  }
  std::printf("LISTENING %d\n", (*server)->port());
  std::fflush(stdout);

  const int received = WaitForSignal();
  swingplate::service::Log(swingplate::service::LogLevel::kInfo, "signal",
                           {{"signal", received == SIGTERM ? "SIGTERM" : "SIGINT"}});
  (*server)->Shutdown(std::chrono::milliseconds(static_cast<long>(grace_s * 1000)),
                      std::chrono::milliseconds(static_cast<long>(drain_delay_s * 1000)));
  server->reset();
  swingplate::service::Log(swingplate::service::LogLevel::kInfo, "exit", {});
  return 0;
}
