// swingplate: the command-line client of a swingplate server (swingplate.v1
// over gRPC). This file only declares the flags (CLI11) and dispatches to the
// commands; everything else lives in the swingplate_cli library.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <tuple>

#include "bearer_token.h"
#include "channel_factory.h"
#include "info_command.h"
#include "jobs_command.h"
#include "number_format.h"
#include "reproduce_command.h"
#include "run_command.h"
#include "scenario_input.h"
#include "sweep_command.h"

namespace cli = swingplate::cli;

namespace {

constexpr const char* kExitCodes = R"(
Exit codes: 0 ok; 1 failure (health: not serving; job failed or cancelled); 2 invalid flags
or an unreadable or invalid input file; 3 run: the run ended but not OK (friction locking,
no convergence, a time or step limit; as swingplate-solve); 4 server unreachable; 5 deadline exceeded;
6 request rejected (invalid argument, unknown job, ...); 7 server limit exceeded; 8 other server error.)";

void AddConnectionFlags(CLI::App& app, cli::ConnectionOptions& c, std::string& token_flag,
                        std::string& token_file) {
  app.add_option(
         "--target,-t", c.target,
         "server address: host:port, ipv4:IP:PORT,IP:PORT,... (several servers), dns:///name:port")
      ->envname("SWINGPLATE_TARGET")
      ->capture_default_str();
  app.add_option("--timeout", c.timeout_s,
                 "deadline per call in seconds (default: 60 for single calls, none for streams)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--lb", c.load_balancing,
                 "load balancing over the target's addresses: round_robin or pick_first")
      ->check(CLI::IsMember({"round_robin", "pick_first"}))
      ->capture_default_str();
  app.add_option("--attempts", c.max_attempts,
                 "attempts per call (and per sweep chunk) on UNAVAILABLE, 1..5")
      ->check(CLI::Range(1, 5))
      ->capture_default_str();
  app.add_flag("--tls", c.tls, "connect with TLS (system root certificates unless --ca-cert)");
  app.add_option("--ca-cert", c.ca_cert_file,
                 "PEM file with the root certificates to trust (implies --tls)");
  app.add_option("--cert", c.cert_file, "PEM client certificate for mutual TLS (with --key)");
  app.add_option("--key", c.key_file, "PEM client private key for mutual TLS (with --cert)");
  app.add_option("--tls-server-name", c.tls_server_name,
                 "the name in the server's certificate, if not the target's host");
  app.add_option("--token", token_flag,
                 "bearer token sent with every call (prefer --token-file or $SWINGPLATE_TOKEN: "
                 "a flag is visible in the process list)");
  app.add_option("--token-file", token_file,
                 "file whose first line is the bearer token (else $SWINGPLATE_TOKEN)");
}

void AddScenarioFlags(CLI::App& app, cli::ScenarioFlags& s, bool file_positional) {
  if (file_positional) {
    // No CLI11 ExistingFile check: it runs before the unknown-flag check, so
    // `run --stiffnes 5e8` said "File does not exist: 5e8" (BuildScenario checks).
    app.add_option("scenario", s.file, "scenario JSON file (proto JSON of swingplate.v1.Scenario)");
  }
  app.add_option("--scenario", s.file, "scenario JSON file");
  app.add_option_function<std::string>(
      "--preset", [&s](const std::string& v) { s.preset = v; },
      "as_printed (default) or paper_reproduction");
  const auto& aliases = cli::ScenarioAliases();
  for (size_t i = 0; i < aliases.size(); ++i) {
    app.add_option_function<double>(
        std::string("--") + aliases[i].alias, [&s, i](double v) { s.alias_values[i] = v; },
        std::string(aliases[i].help) + " (" + aliases[i].path + ")");
  }
  app.add_option(
         "--set", s.sets,
         "set any scenario field: path=value, e.g. solver.integrator=INTEGRATOR_DORMAND_PRINCE_45, "
         "model.link2.stiffness_n_per_m=4e8 (repeatable, applied last)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option_function<std::string>(
      "--label", [&s](const std::string& v) { s.label = v; }, "free text echoed in the results");
  app.add_option_function<uint32_t>(
      "--semicycles",
      [&s](uint32_t n) {
        s.stop_sets = {"stop.kind=STOP_SEMICYCLES", "stop.semicycles=" + std::to_string(n)};
      },
      "stop after N semicycles (reversals of phi1dot; default: the first semicycle)");
  app.add_option_function<double>(
      "--final-time",
      [&s](double t) {
        s.stop_sets = {"stop.kind=STOP_FINAL_TIME", "stop.final_time_s=" + cli::FormatDouble(t)};
      },
      "stop at this time [s] instead of at a semicycle's end");
  app.add_option_function<double>(
      "--max-time", [&s](double t) { s.max_time_set = "stop.max_time_s=" + cli::FormatDouble(t); },
      "safety limit of the semicycle stops [s] (default 20)");
}

void AddSweepFlags(CLI::App& app, cli::SweepFlags& s) {
  AddScenarioFlags(app, s.base, false);
  app.add_option("--sweep", s.sweep_file, "sweep JSON file (proto JSON of swingplate.v1.SweepSpec)")
      ->check(CLI::ExistingFile);
  app.add_option(
         "--axis", s.axes,
         "an axis: field=start:stop:count (linear), field=log:start:stop:count, or field=v1,v2,... "
         "(field: a path or alias such as stiffness, damping, dl, db, r, m0, phi1)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--log-axis", s.log_axes, "a geometrically spaced axis: field=start:stop:count")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_flag("--zip", s.zip, "pair the axes' i-th values instead of every combination");
}

void AddOutputFlags(CLI::App& app, cli::JobOutputOptions& o, const char* default_format) {
  o.format = default_format;
  app.add_option("--format,-f", o.format, "results as csv, jsonl, table or none")
      ->check(CLI::IsMember({"csv", "jsonl", "table", "none"}))
      ->capture_default_str();
  app.add_option("--output,-o", o.output, "write the results to this file (default: stdout)");
  app.add_flag("--quiet,-q", o.quiet, "no progress on stderr");
  app.add_option("--columns", o.columns,
                 "csv: the summary columns, comma-separated (default: all; see the header)")
      ->delimiter(',');
  app.add_option("--order", o.order, "rows by point index (default), or as they arrive (arrival)")
      ->check(CLI::IsMember({"index", "arrival"}))
      ->capture_default_str();
}

int Report(const cli::CliStatus& status) {
  if (status.ok()) return 0;
  std::cerr << "swingplate: " << status.error().message << "\n";
  return static_cast<int>(status.error().code);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swingplate: run swinging-plate simulations on a swingplate server (gRPC)"};
  app.footer(kExitCodes);
  app.require_subcommand(1);
  app.fallthrough();
  cli::ConnectionOptions connection;
  std::string token_flag, token_file;
  AddConnectionFlags(app, connection, token_flag, token_file);
  // Set by the chosen subcommand's callback, run after parsing.
  std::function<cli::CliStatus()> action;

  // run
  cli::RunOptions run;
  auto* run_cmd = app.add_subcommand(
      "run", "simulate one scenario; print its summary, optionally save its history");
  AddScenarioFlags(*run_cmd, run.scenario, true);
  run_cmd->add_flag("--json", run.json, "print the summary as JSON");
  run_cmd->add_flag("--dry-run", run.dry_run,
                    "print the scenario that would be sent, as JSON, and stop");
  run_cmd->add_option("--history", run.history_file, "write the time history to this CSV file");
  run_cmd
      ->add_option("--channels", run.channels,
                   "history channels (default: all; see `swingplate info`)")
      ->delimiter(',');
  run_cmd->add_option("--decimation", run.decimation, "keep every k-th step");
  run_cmd->add_option("--max-samples", run.max_samples,
                      "at most this many history samples (raises decimation)");
  run_cmd->add_option("--batch-size", run.batch_size,
                      "samples per streamed message (server default: 80 KiB of data, 262 samples "
                      "with all channels)");
  run_cmd->add_flag("--events", run.events, "list semicycle ends, friction sign changes, locking");
  run_cmd
      ->add_option("--reconnect", run.reconnect_s,
                   "after a dropped stream, wait this many seconds for a server")
      ->capture_default_str();
  run_cmd->callback([&] { action = [&] { return cli::RunScenarioCommand(connection, run); }; });

  // sweep
  cli::SweepOptions sweep;
  auto* sweep_cmd = app.add_subcommand("sweep", "run a parameter sweep; one result row per point");
  AddSweepFlags(*sweep_cmd, sweep.sweep);
  sweep_cmd->add_option("--format,-f", sweep.format, "csv, jsonl or table")
      ->check(CLI::IsMember({"csv", "jsonl", "table"}))
      ->capture_default_str();
  sweep_cmd->add_option("--output,-o", sweep.output,
                        "write the rows to this file (default: stdout)");
  sweep_cmd->add_option(
      "--chunk", sweep.run.chunk_points,
      "points per call, a point range of the sweep (default: spread over --parallel "
      "calls); the server's max_sweep_points limits each call, not the sweep");
  sweep_cmd
      ->add_option("--parallel", sweep.run.parallel_calls,
                   "calls in flight (spread over the target's servers)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  std::vector<std::string> sweep_history_channels;
  sweep_cmd
      ->add_option("--history-channels", sweep_history_channels,
                   "channels of the per-point history (jsonl)")
      ->delimiter(',');
  sweep_cmd->add_option_function<uint64_t>(
      "--history-max-samples", [&](uint64_t v) { sweep.run.history.set_max_samples(v); },
      "attach a decimated history of at most this many samples to each point (jsonl)");
  sweep_cmd->add_flag("--quiet,-q", sweep.quiet, "no progress on stderr");
  sweep_cmd
      ->add_option("--columns", sweep.columns,
                   "csv: the summary columns, comma-separated (default: all; see the header)")
      ->delimiter(',');
  sweep_cmd->add_flag("--dry-run", sweep.dry_run,
                      "print the sweep spec that would be sent and stop");
  sweep_cmd->callback([&] {
    action = [&] {
      sweep.run.max_attempts = connection.max_attempts;
      for (const auto& c : sweep_history_channels) sweep.run.history.add_channels(c);
      return cli::SweepCommand(connection, sweep);
    };
  });

  // jobs
  auto* jobs_cmd = app.add_subcommand("jobs", "persistent jobs that outlive the connection");
  jobs_cmd->require_subcommand(1);
  cli::JobSubmitOptions submit;
  auto* submit_cmd = jobs_cmd->add_subcommand(
      "submit", "submit a sweep (with --axis/--sweep) or one scenario as a job; prints its id");
  AddSweepFlags(*submit_cmd, submit.sweep);
  submit_cmd->add_option("--request-id", submit.request_id, "idempotency key (default: random)");
  submit_cmd->add_option("--job-label", submit.label, "the job's label");
  submit_cmd
      ->add_option("--history-channels", submit.history_channels, "per-point history channels")
      ->delimiter(',');
  submit_cmd->add_option("--history-max-samples", submit.history_max_samples,
                         "per-point history samples");
  submit_cmd->add_flag("--json", submit.json, "print the job as JSON instead of its id");
  submit_cmd->add_flag("--watch,-w", submit.watch, "then follow it like `jobs watch`");
  AddOutputFlags(*submit_cmd, submit.watch_output, "none");
  submit_cmd->callback([&] { action = [&] { return cli::JobSubmitCommand(connection, submit); }; });

  // status and cancel: a job id, and --json.
  std::string job_id;
  bool job_json = false;
  using JobCommand = cli::CliStatus (*)(const cli::ConnectionOptions&, const std::string&, bool);
  const std::tuple<const char*, const char*, JobCommand> by_id[] = {
      {"status", "a job's state and progress", &cli::JobStatusCommand},
      {"cancel", "cancel a job", &cli::JobCancelCommand}};
  for (const auto& [name, help, command] : by_id) {
    auto* sub = jobs_cmd->add_subcommand(name, help);
    sub->add_option("job", job_id, "job id")->required();
    sub->add_flag("--json", job_json, "print the job as JSON");
    const JobCommand run_it = command;
    sub->callback(
        [&, run_it] { action = [&, run_it] { return run_it(connection, job_id, job_json); }; });
  }

  cli::JobWatchOptions watch;
  auto* watch_cmd = jobs_cmd->add_subcommand(
      "watch", "follow a job's progress and results until it ends (reconnects)");
  watch_cmd->add_option("job", watch.job_id, "job id")->required();
  watch_cmd->add_option("--from-index", watch.from_index, "skip the first N results (by arrival)");
  watch_cmd
      ->add_option("--reconnect", watch.reconnect_s,
                   "give up after this many seconds without a connection")
      ->capture_default_str();
  AddOutputFlags(*watch_cmd, watch.output, "none");
  watch_cmd->callback([&] { action = [&] { return cli::JobWatchCommand(connection, watch); }; });

  cli::JobListOptions list;
  auto* list_cmd = jobs_cmd->add_subcommand("list", "list jobs");
  list_cmd->add_option("--state", list.state,
                       "only jobs in this state (queued, running, succeeded, failed, cancelled)");
  list_cmd->add_option("--page-size", list.page_size, "jobs per request");
  list_cmd->add_flag("--json", list.json, "one JSON object per job");
  list_cmd->callback([&] { action = [&] { return cli::JobListCommand(connection, list); }; });

  cli::JobResultsOptions results;
  auto* results_cmd = jobs_cmd->add_subcommand("results", "a job's stored results, by point index");
  results_cmd->add_option("job", results.job_id, "job id")->required();
  results_cmd->add_option("--start-index", results.start_index, "first point index");
  AddOutputFlags(*results_cmd, results.output, "csv");
  results_cmd->callback(
      [&] { action = [&] { return cli::JobResultsCommand(connection, results); }; });

  // reproduce
  cli::ReproduceOptions reproduce;
  auto* reproduce_cmd = app.add_subcommand(
      "reproduce",
      "recompute the paper's figures on the server; paper vs computed, under both presets");
  reproduce_cmd
      ->add_option("--points", reproduce.points,
                   "stiffness values per Figure 4 curve, 5e7..6.5e8 N/m")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  reproduce_cmd->add_option(
      "--out", reproduce.out_dir,
      "also write reproduction.json, reproduction.md and figure4.csv into this folder");
  reproduce_cmd->add_option("--parallel", reproduce.parallel_calls, "calls in flight")
      ->capture_default_str();
  reproduce_cmd->add_flag("--quiet,-q", reproduce.quiet, "no progress on stderr");
  reproduce_cmd->callback([&] {
    action = [&] {
      reproduce.max_attempts = connection.max_attempts;
      return cli::ReproduceCommand(connection, reproduce);
    };
  });

  // info, health
  bool info_json = false;
  auto* info_cmd =
      app.add_subcommand("info", "the server's model: parameters, presets, channels, limits");
  info_cmd->add_flag("--json", info_json, "as JSON");
  info_cmd->callback([&] { action = [&] { return cli::InfoCommand(connection, info_json); }; });

  cli::HealthOptions health;
  auto* health_cmd =
      app.add_subcommand("health", "grpc.health.v1 check: exit 0 if SERVING (container probe)");
  health_cmd->add_option("--service", health.service, "service name (default: the whole server)");
  health_cmd->add_flag("--wait", health.wait,
                       "wait for the server to come up (within --timeout, default 5 s)");
  health_cmd->add_flag("--quiet,-q", health.quiet, "print nothing");
  health_cmd->callback([&] { action = [&] { return cli::HealthCommand(connection, health); }; });

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "swingplate: " << e.what() << "\nRun with --help for usage.\n";
    return static_cast<int>(cli::ExitCode::kUsage);
  }
  cli::CliResult<std::string> token = cli::ResolveToken(token_flag, token_file);
  if (!token.ok()) return Report(token.error());
  connection.token = *token;
  return Report(action ? action() : cli::Success());
}
