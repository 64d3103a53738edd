// swingplate-dashboard: the browser dashboard's gateway (gateway.h). Parses
// flags, connects to --target like the CLI (client/cpp/channel_factory.h:
// round robin over every address, TLS), serves HTTP on --listen (loopback
// by default), prints "LISTENING <port>" on stdout, stops on SIGINT/SIGTERM.
#include <malloc.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "bearer_token.h"
#include "call_auth.h"
#include "channel_factory.h"
#include "gateway.h"

namespace {

using swingplate::dashboard::Gateway;
using swingplate::dashboard::GatewayOptions;

}  // namespace

int main(int argc, char** argv) {
  // SIGINT/SIGTERM are taken by one thread; blocked here, before any thread
  // exists, so the gRPC and HTTP threads inherit the mask.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  signal(SIGPIPE, SIG_IGN);
  // Large message buffers come and go all the time (docs/toolchain.md, section 4).
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 8 << 20);
  CLI::App app{"swingplate-dashboard: the browser dashboard for a swingplate server"};
  swingplate::cli::ConnectionOptions connection;
  GatewayOptions options;
  std::string listen = "127.0.0.1:8080";
  std::string token_flag, token_file;
  app.add_option("--listen", listen,
                 "host:port to serve HTTP on (default 127.0.0.1:8080, loopback only); "
                 "port 0 picks a free port (printed as LISTENING <port>)");
  app.add_option("--target", connection.target,
                 "the server: any gRPC target (host:port, ipv4:a:p,b:p, dns:///name:port)")
      ->capture_default_str();
  app.add_option("--lb", connection.load_balancing, "round_robin or pick_first")
      ->capture_default_str();
  app.add_option("--attempts", connection.max_attempts,
                 "tries of a unary call on UNAVAILABLE (1-5; gRPC's retry policy)")
      ->check(CLI::Range(1, 5))
      ->capture_default_str();
  app.add_flag("--tls", connection.tls, "connect with TLS (system roots unless --ca-cert)");
  app.add_option("--ca-cert", connection.ca_cert_file, "PEM root certificates (implies --tls)");
  app.add_option("--cert", connection.cert_file, "PEM client certificate (mutual TLS, with --key)");
  app.add_option("--key", connection.key_file, "PEM client key (with --cert)");
  app.add_option("--tls-server-name", connection.tls_server_name,
                 "expected server name when it differs from the target");
  app.add_option("--token", token_flag,
                 "bearer token for calls whose page sends none (prefer --token-file or "
                 "$SWINGPLATE_TOKEN: flags show in ps)");
  app.add_option("--token-file", token_file, "file whose first line is the bearer token");
  app.add_option("--allow-host", options.allowed_hosts,
                 "a Host name the page may be reached by besides localhost/127.0.0.1/[::1] "
                 "(repeatable; '*' = any, e.g. behind an ingress)");
  app.add_option("--max-streams", options.max_streams, "concurrent event streams")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  app.add_option("--max-body-bytes", options.max_body_bytes, "largest request body")
      ->check(CLI::Range(1024, 64 << 20))
      ->capture_default_str();
  app.add_option("--points", options.default_points,
                 "samples per run sent to the page when it asks for no other number")
      ->check(CLI::Range(2, 200000))
      ->capture_default_str();
  app.add_option("--write-timeout", options.write_timeout_s,
                 "seconds a browser may read nothing before its stream is dropped")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  auto token = swingplate::cli::ResolveToken(token_flag, token_file);
  if (!token.ok()) {
    std::cerr << "the gateway's token: " << token.error().message << "\n";
    return 2;
  }
  options.gateway_token = *token;
  const size_t colon = listen.rfind(':');
  int port = -1;
  if (colon != std::string::npos) port = std::atoi(listen.c_str() + colon + 1);
  if (colon == std::string::npos || port < 0 || port > 65535) {
    std::cerr << "--listen: expected host:port, not '" << listen << "'\n";
    return 2;
  }
  std::string host = listen.substr(0, colon);
  if (host.size() > 2 && host.front() == '[') host = host.substr(1, host.size() - 2);
  auto channel = swingplate::cli::CreateChannel(connection);
  if (!channel.ok()) {
    std::cerr << channel.error().message << "\n";
    return static_cast<int>(channel.error().code);
  }
  options.target = connection.target;

  Gateway gateway(options, *channel);
  const int bound = gateway.Bind(host, port);
  if (bound < 0) {
    std::cerr << "cannot listen on " << listen << "\n";
    return 1;
  }
  std::printf("LISTENING %d\n", bound);
  std::fflush(stdout);
  std::cerr << "swingplate-dashboard: http://"
            << (host.find(':') != std::string::npos ? "[" + host + "]" : host) << ":" << bound
            << "/ -> " << connection.target << "\n";
  std::thread stopper([&] {
    int signal_number = 0;
    sigwait(&stop_signals, &signal_number);
    gateway.Stop();
  });
  const bool served = gateway.Run();
  if (stopper.joinable()) {
    // Run() also returns without a signal (a failed accept loop): wake the waiter.
    pthread_kill(stopper.native_handle(), SIGTERM);
    stopper.join();
  }
  return served ? 0 : 1;
}
