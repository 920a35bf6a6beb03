// The run form: case, controllers, learned state, speed, cycles and the paper's parameters per
// joint, as /api/case describes them (unit, bounds, the case's values): case-wide, and each
// selected controller's own (key controllers.<name>.<key>, only the parameters its kind uses).
// Only values changed from the case's are sent; the server checks them with the parameter schema
// and answers an invalid one with its field and message, shown next to that field (and nothing
// starts).
import { JOINTS } from "./units.js";

const $ = (id) => document.getElementById(id);

/// The rows of one parameter table: each parameter per joint, its error slot below it.
function parameterRows(list, prefix, paperJoints) {
  const entries = list.map((p) => {
    const key = prefix + p.key;
    const n = p.list ? (p.key.startsWith("pid.") ? 6 : paperJoints) : 1;
    const shown = Array.from({ length: n }, (_, i) => p.value[Math.min(i, p.value.length - 1)]);
    const cells = shown.map((v, i) => `<td><input data-key="${key}" data-i="${i}" value="${v}" title="${key} ${p.list ? JOINTS[i] : ""}"></td>`);
    const html = `<tr data-key="${key}"><th title="${p.meaning} (${p.source})">${p.key}<br><span class="hint">${p.unit} ${p.bounds}</span></th>${cells.join("")}</tr>` +
      `<tr><td colspan="7" class="field-error" data-error-for="${key}"></td></tr>`;
    return { key, list: p.list, shown, html };
  });
  const head = `<tr><th></th>${JOINTS.map((j) => `<th>${j}</th>`).join("")}</tr>`;
  return { entries, html: head + entries.map((e) => e.html).join("") };
}

export class RunForm {
  constructor() {
    this.description = null;
    this.entries = [];  // every parameter shown: {key, list, shown}
  }

  showCase(d, earlierRuns) {
    this.description = d;
    $("case-description").textContent = d.description;
    $("controllers").innerHTML = "<legend>Controllers</legend>" + d.controllers.map((c) =>
      `<label class="inline"><input type="checkbox" name="controller" value="${c}" ${c === "sofc" || c === "sfrbfnc" ? "checked" : ""}> ${c}</label>`).join("");
    for (const box of document.querySelectorAll("input[name=controller]")) box.addEventListener("change", () => this.buildParameters());
    const states = [["none", "none (initial)"]];
    if (d.results_state) states.push(["results", `as the case file: results/${d.results_from}`]);
    for (const r of earlierRuns) states.push([`run:${r.id}`, `earlier run ${r.id}`]);
    $("initial-state").innerHTML = states.map(([v, t]) => `<option value="${v}">${t}</option>`).join("");
    if (d.results_state) $("initial-state").value = "results";
    this.buildParameters();
  }

  selected() {
    return [...document.querySelectorAll("input[name=controller]:checked")].map((i) => i.value);
  }

  /// The case-wide table, then one table per selected controller; values typed so far are kept.
  buildParameters() {
    const d = this.description;
    const typed = new Map([...document.querySelectorAll("input[data-key]")].map((i) => [`${i.dataset.key}#${i.dataset.i}`, i.value]));
    const wide = parameterRows(d.parameters, "", d.paper_joints);
    $("parameters").innerHTML = wide.html;
    this.entries = [...wide.entries];
    $("controller-parameters").innerHTML = "";
    for (const c of this.selected()) {
      const own = parameterRows(d.controller_parameters[c] ?? [], `controllers.${c}.`, d.paper_joints);
      $("controller-parameters").insertAdjacentHTML("beforeend",
        `<table class="controller-parameters" data-controller="${c}"><caption>${c}</caption>${own.html}</table>`);
      this.entries.push(...own.entries);
    }
    for (const i of document.querySelectorAll("input[data-key]")) {
      const v = typed.get(`${i.dataset.key}#${i.dataset.i}`);
      if (v !== undefined) i.value = v;
    }
  }

  clearErrors() {
    $("form-error").textContent = "";
    for (const e of document.querySelectorAll("[data-error-for]")) e.textContent = "";
    for (const e of document.querySelectorAll("input.invalid")) e.classList.remove("invalid");
  }

  /// The message next to the field it names: the exact key, else the longest key the field holds
  /// (the case reader names parameters.sofc.gamma for the case-wide sofc.gamma).
  showError(field, message) {
    const keys = this.entries.map((e) => e.key);
    const key = keys.includes(field) ? field
      : keys.filter((k) => field.includes(k) && !k.startsWith("controllers.")).sort((a, b) => b.length - a.length)[0];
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
    for (const p of this.entries) {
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
      controllers: this.selected(),
      initial_state: $("initial-state").value,
      speed: Number($("speed").value),
      parameters,
    };
    if ($("cycles").value) body.cycles = Number($("cycles").value);
    return body;
  }
}
