// The run form: case, controllers, learned state, speed, cycles and the paper's parameters per
// joint, as /api/case describes them (unit, bounds, the case's values). Only values changed from
// the case's are sent; the server checks them with the parameter schema and answers an invalid
// one with its field and message, shown next to that field (and nothing starts).
import { JOINTS } from "./units.js";

const $ = (id) => document.getElementById(id);

export class RunForm {
  constructor() {
    this.description = null;
  }

  showCase(d, earlierRuns) {
    this.description = d;
    $("case-description").textContent = d.description;
    $("controllers").innerHTML = "<legend>Controllers</legend>" + d.controllers.map((c) =>
      `<label class="inline"><input type="checkbox" name="controller" value="${c}" ${c === "sofc" || c === "sfrbfnc" ? "checked" : ""}> ${c}</label>`).join("");
    const states = [["none", "none (initial)"]];
    if (d.results_state) states.push(["results", `as the case file: results/${d.results_from}`]);
    for (const r of earlierRuns) states.push([`run:${r.id}`, `earlier run ${r.id}`]);
    $("initial-state").innerHTML = states.map(([v, t]) => `<option value="${v}">${t}</option>`).join("");
    if (d.results_state) $("initial-state").value = "results";
    this.buildParameters(d);
  }

  buildParameters(d) {
    const rows = d.parameters.map((p) => {
      const n = p.list ? (p.key.startsWith("pid.") ? 6 : d.paper_joints) : 1;
      const values = Array.from({ length: n }, (_, i) => p.value[Math.min(i, p.value.length - 1)]);
      p.shown = values;
      const cells = values.map((v, i) => `<td><input data-key="${p.key}" data-i="${i}" value="${v}" title="${p.key} ${p.list ? JOINTS[i] : ""}"></td>`);
      return `<tr data-key="${p.key}"><th title="${p.meaning} (${p.source})">${p.key}<br><span class="hint">${p.unit} ${p.bounds}</span></th>${cells.join("")}</tr>` +
        `<tr><td colspan="7" class="field-error" data-error-for="${p.key}"></td></tr>`;
    });
    const head = `<tr><th></th>${JOINTS.map((j) => `<th>${j}</th>`).join("")}</tr>`;
    $("parameters").innerHTML = head + rows.join("");
  }

  clearErrors() {
    $("form-error").textContent = "";
    for (const e of document.querySelectorAll("[data-error-for]")) e.textContent = "";
    for (const e of document.querySelectorAll("input.invalid")) e.classList.remove("invalid");
  }

  showError(field, message) {
    const key = this.description?.parameters.map((p) => p.key).find((k) => field === k || field.includes(k));
    const slot = key && document.querySelector(`[data-error-for="${key}"]`);
    if (slot) {
      slot.textContent = message;
      for (const i of document.querySelectorAll(`input[data-key="${key}"]`)) i.classList.add("invalid");
    }
    $("form-error").textContent = message;
  }

  /// The request body, or null when a field is not a number (marked).
  request() {
    this.clearErrors();
    const d = this.description;
    const parameters = {};
    let bad = false;
    for (const p of d.parameters) {
      const inputs = [...document.querySelectorAll(`input[data-key="${p.key}"]`)];
      const values = inputs.map((i) => Number(i.value.trim() === "" ? NaN : i.value));
      if (values.some((v) => !Number.isFinite(v))) {
        this.showError(p.key, `${p.key}: every value must be a number`);
        bad = true;
        continue;
      }
      if (values.some((v, i) => v !== p.shown[i])) parameters[p.key] = p.list ? values : values[0];
    }
    if (bad) return null;
    const body = {
      case: d.name,
      controllers: [...document.querySelectorAll("input[name=controller]:checked")].map((i) => i.value),
      initial_state: $("initial-state").value,
      speed: Number($("speed").value),
      parameters,
    };
    if ($("cycles").value) body.cycles = Number($("cycles").value);
    return body;
  }
}
