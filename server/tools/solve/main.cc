// swingplate-solve: runs one scenario locally (no network) and prints its
// Summary as JSON; optionally writes the per-step history as CSV.
// Exit codes: 0 ok, 1 I/O error, 2 usage error or invalid scenario (stderr
// names the field), 3 the run ended with a status other than RUN_STATUS_OK
// (the summary is still printed).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>

#include "convert/scenario_conversion.h"
#include "solver/simulation.h"
#include "tools/solve/csv_history_sink.h"
#include "tools/solve/scenario_flags.h"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitIo = 1;
constexpr int kExitUsage = 2;
constexpr int kExitRunStatus = 3;

// The message, then every problem on its own line when there are several.
int Fail(const std::string& what, const swingplate::Status& status) {
  std::cerr << "swingplate-solve: " << what << ": " << status.message() << "\n";
  if (status.problems().size() > 1) {
    for (const swingplate::FieldProblem& p : status.problems())
      std::cerr << "  " << p.field << ": " << p.rule << "\n";
  }
  return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace swingplate;
  solve::ScenarioFlags flags;
  bool compact = false, print_resolved = false;
  std::string history_path, channel_list;
  long every = 1;

  CLI::App app{
      "Runs one swinging-plate scenario locally and prints its summary as JSON.\n"
      "The scenario is the proto JSON mapping of swingplate.v1.Scenario; flags override the file.\n"
      "Exit codes: 0 ok, 1 I/O error, 2 usage or invalid scenario, 3 run status not OK."};
  app.option_defaults()->always_capture_default(false);
  app.add_option("--scenario", flags.scenario_file, "scenario JSON file (swingplate.v1.Scenario)")
      ->check(CLI::ExistingFile);
  app.add_option("--preset", flags.preset, "as_printed (default) or paper_reproduction");
  app.add_option("--label", flags.label, "free text echoed in the summary");
  app.add_option("--stiffness", flags.stiffness, "c [N/m], all members (model.stiffness_n_per_m)");
  auto* damping = app.add_option("--damping", flags.damping,
                                 "damping factor D, all members (model.damping_factor)");
  auto* viscosity =
      app.add_option("--viscosity", flags.viscosity, "dashpot viscosity beta [N s/m], all members");
  damping->excludes(viscosity);
  app.add_option("--dl", flags.dl, "design variant Dl [m]: link 2 is Dl longer");
  app.add_option("--db", flags.db, "design variant Db [m]: b1 -= Db, b2 += Db");
  app.add_option("--r", flags.r, "friction radius r [m], all hinges");
  app.add_option("--m0", flags.m0, "friction torque M0 [N m], all hinges");
  app.add_option("--phi1-deg", flags.phi1_deg, "phi1(0) [deg]");
  app.add_option("--method", flags.method, "friction solver")
      ->check(CLI::IsMember({"fixed_point", "newton"}));
  app.add_option("--integrator", flags.integrator, "time integrator")
      ->check(CLI::IsMember({"rk4", "dp45"}));
  app.add_option("--step", flags.step, "h [s] (RK4 step; DP45 first step)");
  app.add_option("--stop", flags.stop, "first_semicycle | semicycles:N | time:T");
  app.add_option(
         "--set", flags.sets,
         "path=value for any scenario field or alias: a number, an enum name, true or "
         "false, a string (e.g. solver.integrator=INTEGRATOR_DORMAND_PRINCE_45; repeatable)")
      ->allow_extra_args(false);
  app.add_flag("--compact", compact, "print the JSON on one line");
  app.add_flag(
      "--print-resolved", print_resolved,
      "print the resolved scenario (every field explicit) as JSON and exit without running");
  app.add_option("--history", history_path, "write the per-step history to this CSV file");
  app.add_option("--channels", channel_list, "history columns, comma separated (default: all)");
  app.add_option("--every", every, "history: keep every k-th step")->check(CLI::PositiveNumber);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }

  Result<v1::Scenario> message = solve::BuildScenarioMessage(flags);
  if (!message.ok()) return Fail("invalid scenario", message.status());
  Result<Scenario> scenario = convert::ResolveScenario(*message);
  if (!scenario.ok()) return Fail("invalid scenario", scenario.status());
  if (print_resolved) {
    std::cout << convert::ToJson(convert::ResolvedMessage(*message, *scenario), !compact) << "\n";
    return kExitOk;
  }

  Result<std::vector<int>> channels = solve::ParseChannelList(channel_list);
  if (!channels.ok()) return Fail("invalid option", channels.status());
  std::FILE* history = nullptr;
  if (!history_path.empty()) {
    history = std::fopen(history_path.c_str(), "w");
    if (history == nullptr) {
      std::cerr << "swingplate-solve: --history: cannot open \"" << history_path
                << "\" for writing\n";
      return kExitUsage;
    }
  }
  solve::CsvHistorySink sink(history, std::move(channels).value(), every);
  if (history != nullptr) sink.WriteHeader();

  Result<Summary> summary = Simulate(*scenario, history != nullptr ? &sink : nullptr);
  const bool history_ok =
      history == nullptr || (std::fflush(history) == 0 && !std::ferror(history));
  if (history != nullptr) std::fclose(history);
  if (!summary.ok()) return Fail("invalid scenario", summary.status());

  v1::Summary out = convert::ToMessage(*summary);
  out.set_label(message->label());
  std::cout << convert::ToJson(out, !compact) << "\n";
  if (!history_ok) {
    std::cerr << "swingplate-solve: --history: write to \"" << history_path << "\" failed\n";
    return kExitIo;
  }
  return summary->status == RunStatus::kOk ? kExitOk : kExitRunStatus;
}
