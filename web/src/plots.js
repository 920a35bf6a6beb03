// Live uPlot charts per paper joint J1..J5: the tracking error of every controller, and the
// control voltage (fuzzy part, network part, total; the paper's Figs. 7-9(b)) of one controller.
// Each chart holds the current cycle at the sample index k (arrays of the cycle's length, null
// where no sample came: the stream is decimated at high speed); a controller's new cycle clears it.
import uPlot from "uplot";
import { unitOf } from "./units.js";

const COLORS = ["#1565c0", "#c62828", "#2e7d32", "#6a1b9a", "#ef6c00", "#00838f"];
const PAPER_JOINTS = 5;

function makeChart(parent, title, seriesNames, width) {
  const series = [{ label: "t (s)" }, ...seriesNames.map((name, i) => ({
    label: name, stroke: COLORS[i % COLORS.length], width: 1.4, spanGaps: true, points: { show: false },
  }))];
  const data = [[0], ...seriesNames.map(() => [null])];
  return new uPlot({ title, width, height: 150, series, scales: { x: { time: false } }, legend: { live: false } }, data, parent);
}

export class JointPlots {
  constructor(root) {
    this.root = root;
    this.controllers = [];
    this.voltageOf = null;
    this.charts = [];
    this.coverage = {}; // plot name -> {min t, max t, points} of the samples received (the browser test reads it)
    this.progress = 0;  // how far the shown controller is through its cycle, 0..1
    this.dirty = false;
    // Redrawn at most every 250 ms: the stream comes at up to 200 messages/s per controller.
    setInterval(() => { if (this.dirty) this.redraw(); }, 250);
  }

  reset(controllers, voltageOf) {
    this.controllers = controllers;
    this.voltageOf = voltageOf;
    this.cycleOf = {};
    this.samples = 0;
    this.root.innerHTML = "";
    this.coverage = {};
    const width = Math.max(260, Math.floor(this.root.clientWidth / 2) - 8);
    this.charts = [];
    for (let j = 0; j < PAPER_JOINTS; ++j) {
      const e = makeChart(this.root, `J${j + 1} error (${unitOf(j)})`, controllers, width);
      const v = makeChart(this.root, `J${j + 1} voltage of ${voltageOf} (V)`, ["fuzzy", "network", "total"], width);
      this.charts.push({ e, v, eData: null, vData: null });
    }
  }

  ensureLength(n) {
    if (this.samples === n) return;
    this.samples = n;
    const xs = Array.from({ length: n }, (_, k) => k * 0.005);
    for (const c of this.charts) {
      c.eData = [xs, ...this.controllers.map(() => new Array(n).fill(null))];
      c.vData = [xs, [], [], []].map((a, i) => (i === 0 ? xs : new Array(n).fill(null)));
    }
  }

  note(name, t) {
    const c = this.coverage[name] ?? (this.coverage[name] = { min: t, max: t, points: 0 });
    c.min = Math.min(c.min, t); c.max = Math.max(c.max, t); c.points += 1;
  }

  newCycle(msg, index) {
    if (this.cycleOf[msg.controller] === msg.cycle) return;
    this.cycleOf[msg.controller] = msg.cycle;
    for (const c of this.charts) {
      c.eData[index + 1].fill(null);
      if (msg.controller === this.voltageOf) for (let s = 1; s <= 3; ++s) c.vData[s].fill(null);
    }
  }

  onError(msg) {
    const index = this.controllers.indexOf(msg.controller);
    if (index < 0) return;
    this.ensureLength(msg.samples);
    this.newCycle(msg, index);
    for (let j = 0; j < PAPER_JOINTS; ++j) {
      this.charts[j].eData[0][msg.k] = msg.t;
      this.charts[j].eData[index + 1][msg.k] = msg.error[j];
      this.note(`J${j + 1}.error`, msg.t);
    }
    this.dirty = true;
  }

  onVoltage(msg) {
    if (msg.controller !== this.voltageOf || this.charts.length === 0) return;
    this.ensureLength(msg.samples);
    this.progress = msg.k / (msg.samples - 1);
    for (let j = 0; j < PAPER_JOINTS; ++j) {
      const d = this.charts[j].vData;
      d[1][msg.k] = msg.fuzzy[j]; d[2][msg.k] = msg.network[j]; d[3][msg.k] = msg.total[j];
      this.note(`J${j + 1}.voltage`, msg.t);
    }
    this.dirty = true;
  }

  redraw() {
    this.dirty = false;
    for (const c of this.charts) {
      if (c.eData) c.e.setData(c.eData);
      if (c.vData) c.v.setData(c.vData);
    }
  }
}
