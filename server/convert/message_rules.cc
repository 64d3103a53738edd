#include "convert/message_rules.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "convert/field_reflection.h"
#include "convert/parameter_specs.h"
#include "status/problem_list.h"

namespace swingplate::convert {
namespace {

using google::protobuf::FieldDescriptor;

void CheckExclusiveDamping(const google::protobuf::Message& m, const std::string& prefix,
                           ProblemList* problems) {
  const auto& type = *m.GetDescriptor();
  const auto& r = *m.GetReflection();
  const FieldDescriptor* viscosity = type.FindFieldByName("viscosity_n_s_per_m");
  const FieldDescriptor* damping = type.FindFieldByName("damping_factor");
  if (r.HasField(m, viscosity) && r.HasField(m, damping)) {
    problems->Add(prefix + "damping_factor",
                  "must not be set together with " + prefix +
                      "viscosity_n_s_per_m (give the viscosity beta or the damping factor D)");
  }
}

template <typename IsValid>
void CheckEnum(int value, IsValid is_valid, const char* field, ProblemList* problems) {
  if (!is_valid(value)) problems->Add(field, "unknown enum value " + std::to_string(value));
}

bool IsSet(const v1::Scenario& m, const std::string& path) {
  Result<FieldChain> chain = ResolveNumericPath(*v1::Scenario::descriptor(), path, path);
  return chain.ok() && ReadIfSet(m, *chain).has_value();
}

bool ModelHas(const v1::Model& model, const std::string& field) {
  const FieldDescriptor* f = v1::Model::descriptor()->FindFieldByName(field);
  return f != nullptr && !f->is_repeated() && model.GetReflection()->HasField(model, f);
}

// The field the user set that produced the resolved value at `field`.
std::string SourceField(const v1::Scenario& m, const std::string& field) {
  if (IsSet(m, field)) return field;
  const v1::Model& model = m.model();
  const std::string link_prefix = "model.link", hinge_prefix = "model.hinge";
  const bool is_link = field.rfind(link_prefix, 0) == 0;
  const bool is_hinge = field.rfind(hinge_prefix, 0) == 0;
  if (is_link || is_hinge) {
    const size_t dot = field.find('.', 6);
    const std::string member = field.substr(0, dot + 1);  // "model.link2."
    const std::string leaf = field.substr(dot + 1);
    if (leaf == "viscosity_n_s_per_m") {
      if (IsSet(m, member + "damping_factor")) return member + "damping_factor";
      if (model.has_damping_factor()) return "model.damping_factor";
    }
    if (leaf == "length_m" && member == "model.link2." && model.has_delta_l_m())
      return "model.delta_l_m";
    if (ModelHas(model, leaf)) return "model." + leaf;
    return field;
  }
  if ((field == "model.plate.b1_m" || field == "model.plate.b2_m") && model.has_delta_b_m())
    return "model.delta_b_m";
  if (field == "initial.equilibrium.l1_offset_m" && model.has_delta_l_m()) return "model.delta_l_m";
  return field;
}

}  // namespace

void CheckMessageRules(const v1::Scenario& message, ProblemList* problems_out) {
  ProblemList& problems = *problems_out;
  Status internal = ForEachSetNumber(
      message, [&problems](const std::string& path, const FieldDescriptor&, double value) {
        // Informational (scenario.proto, Provenance): never checked or used.
        if (path.rfind("provenance.", 0) == 0) return Status::Ok();
        const ParameterSpec* spec = FindParameterSpec(path);
        // A numeric field missing from the table is a programming error (a test
        // checks the table covers the proto), not the user's.
        if (spec == nullptr) return Status::Internal("no ParameterSpec for scenario field " + path);
        problems.Add(CheckRange(*spec, value));
        return Status::Ok();
      });
  problems.Add(internal);

  const v1::Model& model = message.model();
  CheckExclusiveDamping(model, "model.", &problems);
  const v1::Link* links[3] = {&model.link1(), &model.link2(), &model.link3()};
  for (int k = 0; k < 3; ++k)
    CheckExclusiveDamping(*links[k], "model.link" + std::to_string(k + 1) + ".", &problems);

  CheckEnum(model.friction_law().kind(), v1::FrictionLawKind_IsValid, "model.friction_law.kind",
            &problems);
  const v1::SolverOptions& solver = message.solver();
  CheckEnum(solver.friction_method(), v1::FrictionMethod_IsValid, "solver.friction_method",
            &problems);
  CheckEnum(solver.integrator(), v1::Integrator_IsValid, "solver.integrator", &problems);
  CheckEnum(solver.formulation(), v1::Formulation_IsValid, "solver.formulation", &problems);
  const v1::StopCondition& stop = message.stop();
  CheckEnum(stop.kind(), v1::StopKind_IsValid, "stop.kind", &problems);
  // The end time has no meaningful default: a run "until t" needs the t.
  if (stop.kind() == v1::STOP_FINAL_TIME && !stop.has_final_time_s())
    problems.Add("stop.final_time_s", "is required with stop.kind STOP_FINAL_TIME");
}

Status AttributeSolverError(const v1::Scenario& message, const Status& solver_error) {
  if (solver_error.code() != StatusCode::kInvalidArgument || solver_error.problems().empty())
    return solver_error;
  // Re-addressed one by one, keeping the list as it is (already capped).
  std::vector<FieldProblem> problems;
  for (const FieldProblem& p : solver_error.problems()) {
    const std::string source = p.field.empty() ? p.field : SourceField(message, p.field);
    if (source == p.field) {
      problems.push_back(p);
    } else {
      problems.push_back({source, p.rule + " (checked on the resolved " + p.field + ")"});
    }
  }
  return Status::InvalidArguments(std::move(problems));
}

}  // namespace swingplate::convert
