// The scenario form, built from the server's ModelInfo: every parameter with
// its unit, default and valid range; the design variants Dl and Db first,
// with the paper's values one click away. An empty field takes the preset's
// value. Server field violations are shown next to the field they name.

const VARIANTS = {
  "model.delta_l_m": [["-0.1 mm", -1e-4], ["0", 0], ["+0.1 mm", 1e-4]],
  "model.delta_b_m": [["0", 0], ["0.5 m", 0.5]],
  "model.stiffness_n_per_m": [["5e7", 5e7], ["5e8", 5e8], ["6.5e8", 6.5e8]],
};
// Scenario fields the API holds in unsigned integers.
const INTEGER_FIELDS = new Set(["solver.friction_max_iterations", "stop.semicycles"]);

function range(p) {
  const lo = p.min === "-Infinity" || p.min === -Infinity ? "-inf" : p.min;
  const hi = p.max === "Infinity" || p.max === Infinity ? "inf" : p.max;
  return `${p.min_exclusive ? "(" : "["}${lo}, ${hi}]`;
}

function groupOf(field) {
  const parts = field.split(".");
  return parts.length > 2 ? parts.slice(0, 2).join(".") : parts[0];
}

export class ScenarioForm {
  constructor(info, elements) {
    this.info = info;
    this.inputs = new Map();   // field path -> <input>
    this.errors = new Map();   // field path -> error element
    this.el = elements;
    this.build();
  }

  build() {
    const { presets, variantBox, groups } = this.el;
    for (const p of this.info.presets) {
      const option = document.createElement("option");
      option.value = p.name; option.textContent = p.name; option.title = p.description;
      presets.append(option);
    }
    presets.value = this.info.presets.some(p => p.name === "paper_reproduction") ? "paper_reproduction" : "";
    const byGroup = new Map();
    for (const p of this.info.parameters) {
      if (VARIANTS[p.field]) { variantBox.append(this.row(p, true)); continue; }
      const g = groupOf(p.field);
      if (!byGroup.has(g)) byGroup.set(g, []);
      byGroup.get(g).push(p);
    }
    for (const [group, params] of byGroup) {
      const details = document.createElement("details");
      details.className = "group";
      details.open = group === "model";
      const summary = document.createElement("summary");
      summary.textContent = `${group} (${params.length})`;
      details.append(summary, ...params.map(p => this.row(p, false)));
      groups.append(details);
    }
  }

  row(p, variant) {
    const row = document.createElement("div");
    row.className = "param";
    row.dataset.field = p.field;
    const id = "p-" + p.field.replaceAll(".", "-");
    const label = document.createElement("label");
    label.htmlFor = id;
    label.textContent = variant ? p.description.split(":")[0] + " (" + p.field.split(".").pop() + ")"
                                : p.field.split(".").slice(groupOf(p.field).split(".").length).join(".");
    label.title = `${p.field}: ${p.description}`;
    const input = document.createElement("input");
    input.id = id;
    input.dataset.field = p.field;
    input.inputMode = "decimal";
    input.placeholder = String(p.default_value);
    input.title = p.description;
    input.addEventListener("input", () => this.clearError(p.field));
    const unit = document.createElement("span");
    unit.className = "unit";
    unit.textContent = p.unit;
    const rangeText = document.createElement("span");
    rangeText.className = "range";
    rangeText.textContent = `default ${p.default_value}, valid ${range(p)}`;
    const error = document.createElement("div");
    error.className = "field-error";
    error.dataset.for = p.field;
    row.append(label, input, unit);
    if (VARIANTS[p.field]) {
      const quick = document.createElement("div");
      quick.className = "quick";
      for (const [text, value] of VARIANTS[p.field]) {
        const b = document.createElement("button");
        b.type = "button"; b.textContent = text;
        b.addEventListener("click", () => { input.value = String(value); this.clearError(p.field); });
        quick.append(b);
      }
      row.append(quick);
    }
    row.append(rangeText, error);
    this.inputs.set(p.field, input);
    this.errors.set(p.field, error);
    return row;
  }

  // The Scenario (proto JSON) of the form; throws a list of local problems.
  scenario() {
    const scenario = {};
    const preset = this.el.presets.value;
    if (preset) scenario.preset = preset;
    const problems = [];
    for (const [field, input] of this.inputs) {
      const text = input.value.trim();
      if (text === "") continue;
      const value = Number(text);
      if (!Number.isFinite(value) || (INTEGER_FIELDS.has(field) && !Number.isInteger(value))) {
        problems.push({ field, description: INTEGER_FIELDS.has(field) ? "must be a whole number" : "must be a number" });
        continue;
      }
      setPath(scenario, field, value);
    }
    const kind = this.el.stopKind.value;
    if (kind !== "STOP_FIRST_SEMICYCLE") setPath(scenario, "stop.kind", kind);
    if (this.el.integrator.value) setPath(scenario, "solver.integrator", this.el.integrator.value);
    if (problems.length) throw { fieldViolations: problems, message: "some fields are not numbers" };
    return scenario;
  }

  set(field, value) {
    const input = this.inputs.get(field);
    if (input) input.value = value === "" ? "" : String(value);
  }

  clearErrors() { for (const f of this.errors.keys()) this.clearError(f); }
  clearError(field) {
    const e = this.errors.get(field);
    if (e) e.textContent = "";
    const i = this.inputs.get(field);
    if (i) i.classList.remove("invalid");
  }

  // Shows each violation at its field; returns those that name no field of the form.
  showViolations(violations) {
    const unplaced = [];
    for (const v of violations) {
      const field = formField(v.field, this.inputs);
      if (!field) { unplaced.push(v); continue; }
      const e = this.errors.get(field);
      e.textContent = (e.textContent ? e.textContent + "; " : "") + v.description;
      this.inputs.get(field).classList.add("invalid");
      const group = this.inputs.get(field).closest("details");
      if (group) group.open = true;
    }
    return unplaced;
  }
}

// "scenario.model.x", "sweep.base.model.x", "base.model.x" -> "model.x".
export function formField(path, inputs) {
  const parts = (path || "").split(".");
  for (let i = 0; i < parts.length; ++i) {
    const candidate = parts.slice(i).join(".");
    if (inputs.has(candidate)) return candidate;
  }
  return null;
}

export function setPath(object, path, value) {
  const parts = path.split(".");
  let node = object;
  for (const p of parts.slice(0, -1)) node = node[p] = node[p] || {};
  node[parts[parts.length - 1]] = value;
}
