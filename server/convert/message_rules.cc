#include "convert/message_rules.h"

#include <cmath>
#include <string>

#include "convert/field_reflection.h"
#include "convert/parameter_specs.h"

namespace swingplate::convert {
namespace {

using google::protobuf::FieldDescriptor;

Status CheckExclusiveDamping(const google::protobuf::Message& m, const std::string& prefix) {
  const auto& type = *m.GetDescriptor();
  const auto& r = *m.GetReflection();
  const FieldDescriptor* viscosity = type.FindFieldByName("viscosity_n_s_per_m");
  const FieldDescriptor* damping = type.FindFieldByName("damping_factor");
  if (r.HasField(m, viscosity) && r.HasField(m, damping)) {
    return Status::InvalidArgument(
        prefix + "damping_factor",
        "must not be set together with " + prefix +
            "viscosity_n_s_per_m (give the viscosity beta or the damping factor D)");
  }
  return Status::Ok();
}

template <typename IsValid>
Status CheckEnum(int value, IsValid is_valid, const char* field) {
  if (is_valid(value)) return Status::Ok();
  return Status::InvalidArgument(field, "unknown enum value " + std::to_string(value));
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

Status CheckMessageRules(const v1::Scenario& message) {
  Status s =
      ForEachSetNumber(message, [](const std::string& path, const FieldDescriptor&, double value) {
        if (!std::isfinite(value)) return Status::InvalidArgument(path, "must be a finite number");
        const ParameterSpec* spec = FindParameterSpec(path);
        // A numeric field missing from the table is a programming error (a test
        // checks the table covers the proto), not the user's.
        if (spec == nullptr) return Status::Internal("no ParameterSpec for scenario field " + path);
        return CheckRange(*spec, value);
      });
  if (!s.ok()) return s;

  const v1::Model& model = message.model();
  if (!(s = CheckExclusiveDamping(model, "model.")).ok()) return s;
  const v1::Link* links[3] = {&model.link1(), &model.link2(), &model.link3()};
  for (int k = 0; k < 3; ++k) {
    if (!(s = CheckExclusiveDamping(*links[k], "model.link" + std::to_string(k + 1) + ".")).ok())
      return s;
  }

  const v1::SolverOptions& solver = message.solver();
  if (!(s = CheckEnum(solver.friction_method(), v1::FrictionMethod_IsValid,
                      "solver.friction_method"))
           .ok())
    return s;
  if (!(s = CheckEnum(solver.integrator(), v1::Integrator_IsValid, "solver.integrator")).ok())
    return s;
  if (!(s = CheckEnum(solver.formulation(), v1::Formulation_IsValid, "solver.formulation")).ok())
    return s;
  return CheckEnum(message.stop().kind(), v1::StopKind_IsValid, "stop.kind");
}

Status AttributeSolverError(const v1::Scenario& message, const Status& solver_error) {
  if (solver_error.code() != StatusCode::kInvalidArgument || solver_error.field().empty())
    return solver_error;
  const std::string source = SourceField(message, solver_error.field());
  if (source == solver_error.field()) return solver_error;
  return Status::InvalidArgument(
      source, solver_error.rule() + " (checked on the resolved " + solver_error.field() + ")");
}

}  // namespace swingplate::convert
