// The per-cycle RMS / max table (from /armbench/cycle_metrics) and the runs of this session with
// links to their output directories and their last cycle's RMS side by side (the comparison).
const $ = (id) => document.getElementById(id);
const PAPER = ["J1", "J2", "J3", "J4", "J5"];

export class MetricsTable {
  constructor() { this.rows = []; }
  reset() { this.rows = []; this.draw(); }
  onMetrics(msg) { this.rows.push(msg); this.draw(); }
  draw() {
    const head = `<tr><th>controller</th><th>cycle</th>${PAPER.map((j) => `<th>${j} RMS</th><th>${j} max</th>`).join("")}</tr>`;
    const body = this.rows.slice(-12).map((m) => {  // the latest cycles
      const by = Object.fromEntries(m.rows.map((r) => [r.channel, r]));
      return `<tr><td>${m.controller}</td><td>${m.cycle}</td>${PAPER.map((j) =>
        by[j] ? `<td>${by[j].rms_error.toFixed(3)}</td><td>${by[j].max_abs_error.toFixed(3)}</td>` : "<td></td><td></td>").join("")}</tr>`;
    });
    $("metrics").innerHTML = head + body.join("");
  }
}

// metrics.csv of a run: the last cycle's RMS per controller and joint.
function lastCycleRms(csv) {
  const [header, ...lines] = csv.trim().split("\n");
  const col = Object.fromEntries(header.split(",").map((h, i) => [h, i]));
  const last = {};
  for (const line of lines) {
    const f = line.split(",");
    const c = f[col.controller], cycle = Number(f[col.cycle]);
    if (!last[c] || cycle > last[c].cycle) last[c] = { cycle, rms: {} };
    if (cycle === last[c].cycle) last[c].rms[f[col.channel]] = Number(f[col.rms_error]);
  }
  return last;
}

export async function drawRuns(runs, fetchText) {
  const rows = [];
  for (const r of runs.slice().reverse()) {
    const links = r.files.map((f) => `<a href="${r.output}${f}" target="_blank">${f}</a>`).join(" ");
    let rms = "";
    if (r.files.includes("metrics.csv")) {
      const last = lastCycleRms(await fetchText(`${r.output}metrics.csv`));
      rms = Object.entries(last).map(([c, v]) => `${c} c${v.cycle}: ${PAPER.map((j) => (v.rms[j] ?? NaN).toFixed(3)).join(" / ")}`).join("<br>");
    }
    rows.push(`<tr><td>${r.id}</td><td>${r.state}</td><td style="text-align:left">${rms}</td><td style="text-align:left">${links}</td></tr>`);
  }
  $("runs").innerHTML = `<tr><th>run</th><th>state</th><th>last cycle RMS J1..J5</th><th>files</th></tr>` + rows.join("");
}
