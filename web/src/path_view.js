// The tool path against the desired path (the paper's Fig. 10(b) for Case 3's square), drawn on a
// 2D canvas in the plane of the two axes along which the desired path spans most. Points are
// kept per controller for its current cycle.
const COLORS = ["#1565c0", "#c62828", "#2e7d32", "#6a1b9a", "#ef6c00"];
const AXES = ["x", "y", "z"];

export class PathView {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d");
    this.reset([]);
    // Redrawn at most every 250 ms: the stream comes at up to 200 messages/s per controller.
    setInterval(() => { if (this.dirty) this.draw(); }, 250);
  }

  reset(controllers) {
    this.controllers = controllers;
    this.reference = [];
    this.measured = Object.fromEntries(controllers.map((c) => [c, []]));
    this.cycleOf = {};
    this.dirty = true;
  }

  onPose(msg) {
    if (!(msg.controller in this.measured)) return;
    if (this.cycleOf[msg.controller] !== msg.cycle) {
      this.cycleOf[msg.controller] = msg.cycle;
      this.measured[msg.controller] = [];
    }
    this.measured[msg.controller].push(msg.measured);
    if (msg.controller === this.controllers[0] && msg.cycle === 1) this.reference.push(msg.reference);
    this.dirty = true;
  }

  plane() {
    const span = AXES.map((a) => {
      const v = this.reference.map((p) => p[a]);
      return v.length ? Math.max(...v) - Math.min(...v) : 0;
    });
    const order = [0, 1, 2].sort((a, b) => span[b] - span[a]);
    return [AXES[Math.min(order[0], order[1])], AXES[Math.max(order[0], order[1])]];
  }

  draw() {
    this.dirty = false;
    const { ctx, canvas } = this;
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    const all = [this.reference, ...Object.values(this.measured)].flat();
    if (all.length < 2) return;
    const [u, v] = this.plane();
    const us = all.map((p) => p[u]), vs = all.map((p) => p[v]);
    const pad = 30, lo = [Math.min(...us), Math.min(...vs)], hi = [Math.max(...us), Math.max(...vs)];
    const scale = Math.min((canvas.width - 2 * pad) / Math.max(hi[0] - lo[0], 1), (canvas.height - 2 * pad) / Math.max(hi[1] - lo[1], 1));
    const at = (p) => [pad + (p[u] - lo[0]) * scale, canvas.height - pad - (p[v] - lo[1]) * scale];
    const line = (pts, color, dash) => {
      ctx.beginPath(); ctx.setLineDash(dash); ctx.strokeStyle = color; ctx.lineWidth = 1.5;
      pts.forEach((p, i) => (i ? ctx.lineTo(...at(p)) : ctx.moveTo(...at(p))));
      ctx.stroke();
    };
    line(this.reference, "#888", [6, 4]);
    this.controllers.forEach((c, i) => line(this.measured[c], COLORS[i % COLORS.length], []));
    ctx.setLineDash([]); ctx.fillStyle = "#333";
    ctx.fillText(`${u} (mm) →`, canvas.width - 70, canvas.height - 8);
    ctx.fillText(`↑ ${v} (mm)`, 4, 12);
    ctx.fillText("- - desired", 4, canvas.height - 8);
    this.controllers.forEach((c, i) => { ctx.fillStyle = COLORS[i % COLORS.length]; ctx.fillText(c, 80 + 60 * i, canvas.height - 8); });
  }
}
