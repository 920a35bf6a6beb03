// The cost of armbench-rt --telemetry to the real-time loop: the 99th percentile of the per-cycle
// execution time (timing_cycles.csv: wake-up to the end of the cycle's write and, with telemetry,
// its ring push) with telemetry on (and one Foxglove client subscribed to every channel, decoding
// every message as a page would) against off, measured side by side: ROUNDS rounds of one run
// each way, the order alternating (off/on, on/off, ...) so that a drift of the machine's load
// falls on both; a third run per round, "idle", has telemetry on with no client (the loop's own
// cost: the push and the drain thread, no payloads). Prints, per round and pooled, p99
// execution and p99 wake-up latency and the ratios to off; writes OUT/telemetry_overhead.csv. Case 2 held by the PID baseline on the
// virtual card, the supervisor's tracking-error, overrun and encoder-jump limits relaxed (as
// measure_jitter does the first two: a stall of the machine must not end the run being measured).
// Usage: node hw/tools/telemetry_overhead.mjs ARMBENCH_RT [ROUNDS=5] [SECONDS=20] [OUT_DIR]
// Needs web/node_modules (scripts/setup) for the Foxglove client.
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { spawn } from "node:child_process";
import { createRequire } from "node:module";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { tmpdir } from "node:os";

const src = resolve(dirname(fileURLToPath(import.meta.url)), "../..");
const [exe, roundsArg = "5", secondsArg = "20", outArg] = process.argv.slice(2);
if (!exe) {
  console.error("usage: node hw/tools/telemetry_overhead.mjs ARMBENCH_RT [ROUNDS] [SECONDS] [OUT_DIR]");
  process.exit(1);
}
const rounds = Number(roundsArg), seconds = Number(secondsArg);
const out = outArg ?? mkdtempSync(join(tmpdir(), "armbench-telemetry-"));
mkdirSync(out, { recursive: true });
const require = createRequire(join(src, "web", "package.json"));
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const WebSocket = require("ws");

// The shipped rt.yaml with the three limits relaxed; Case 2 with the PID baseline; the card at its start pose.
const rtYaml = readFileSync(join(src, "hw/config/rt.yaml"), "utf8")
  .replace(/max_tracking_error: [0-9.]+/g, "max_tracking_error: 100000")
  .replace(/max_consecutive_overruns: [0-9]+/g, "max_consecutive_overruns: 1000000")
  .replace(/max_speed: [0-9.]+/g, "max_speed: 1000000")
  .replace(/actuators: \.\.\/\.\.\/models\//g, `actuators: ${src}/models/`);
writeFileSync(join(out, "rt_measure.yaml"), rtYaml);
const caseYaml = readFileSync(join(src, "experiments/case2.yaml"), "utf8")
  .replace(/\.\.\/models\//g, `${src}/models/`).replace(/^initial_state_from:.*$/m, "").replace(/^controllers:[\s\S]*$/m, "");
writeFileSync(join(out, "case2_pid.yaml"), caseYaml + "controllers:\n  pid: {}\n");
writeFileSync(join(out, "card.yaml"), `urdf: ${src}/models/rvm1_slide.urdf\nactuators: ${src}/models/rvm1_slide.actuators.yaml\n` +
  "initial_position: [-430.0, 60.83, 57.84, -1.55, -56.28, 0.0]\n");
const env = { ...process.env, ARMBENCH_VPCI8136_CONFIG: join(out, "card.yaml") };

/// One armbench-rt run; with telemetry, one client subscribed to every channel. Resolves with its cycles.
function run(dir, mode) {
  const telemetry = mode !== "off", subscribe = mode === "on";
  return new Promise((done, fail) => {
    const args = ["--config", join(out, "rt_measure.yaml"), join(out, "case2_pid.yaml"), "--controller", "pid",
      "--duration", String(seconds), "--out", dir, "--force", "--quiet"];
    if (telemetry) args.push("--telemetry", "--telemetry-port", "0");
    const proc = spawn(exe, args, { env, stdio: ["ignore", "pipe", "pipe"] });
    let text = "", err = "", received = 0, client = null;
    proc.stderr.on("data", (d) => { err += d; });
    proc.stdout.on("data", (d) => {
      text += d;
      const m = text.match(/listening on http:\/\/[^\s]+:(\d+)\//);
      if (!m || client || !subscribe) return;
      client = new FoxgloveClient({ ws: new WebSocket(`ws://127.0.0.1:${m[1]}/`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
      client.on("advertise", (channels) => channels.forEach((c) => client.subscribe(c.id)));
      client.on("message", ({ data }) => { JSON.parse(new TextDecoder().decode(data)); ++received; });
      client.on("error", () => {});
    });
    proc.on("exit", (code) => {
      if (client) client.close();
      if (code !== 0) return fail(new Error(`armbench-rt exit ${code}: ${err}`));
      const lines = readFileSync(join(dir, "timing_cycles.csv"), "utf8").trim().split("\n");
      const head = lines[0].split(",");
      const col = (name) => lines.slice(1).map((l) => Number(l.split(",")[head.indexOf(name)]));
      done({ execution: col("execution_us"), latency: col("wake_latency_us"), received });
    });
  });
}

// Nearest-rank p99, as hw/src/timing_stats.cpp.
function p99(values) {
  const v = [...values].sort((a, b) => a - b);
  return v[Math.min(v.length - 1, Math.max(0, Math.ceil(0.99 * v.length) - 1))];
}

const modes = ["off", "on", "idle"];
const pooled = Object.fromEntries(modes.map((m) => [m, { execution: [], latency: [] }]));
const rows = ["round,mode,cycles,p99_execution_us,p99_wake_latency_us,messages_received"];
const roundRatios = [], idleRatios = [];
for (let r = 1; r <= rounds; ++r) {
  const order = [["off", "on", "idle"], ["on", "idle", "off"], ["idle", "off", "on"]][(r - 1) % 3];
  const p = {};
  for (const mode of order) {
    const res = await run(join(out, `r${r}_${mode}`), mode);
    pooled[mode].execution.push(...res.execution);
    pooled[mode].latency.push(...res.latency);
    p[mode] = p99(res.execution);
    rows.push(`${r},${mode},${res.execution.length},${p[mode].toFixed(3)},${p99(res.latency).toFixed(3)},${res.received}`);
    console.log(`round ${r} ${mode.padEnd(3)}: ${res.execution.length} cycles, p99 execution ${p[mode].toFixed(1)} us, ` +
      `p99 wake-up latency ${p99(res.latency).toFixed(1)} us${mode === "on" ? `, ${res.received} messages received` : ""}`);
  }
  roundRatios.push(p.on / p.off);
  idleRatios.push(p.idle / p.off);
}
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const ex = Object.fromEntries(modes.map((m) => [m, p99(pooled[m].execution)]));
const la = Object.fromEntries(modes.map((m) => [m, p99(pooled[m].latency)]));
for (const m of modes) rows.push(`all,${m},${pooled[m].execution.length},${ex[m].toFixed(3)},${la[m].toFixed(3)},`);
writeFileSync(join(out, "telemetry_overhead.csv"), rows.join("\n") + "\n");
const fmt = (xs) => xs.map((x) => x.toFixed(3)).join(" ");
console.log(`pooled p99 execution: off ${ex.off.toFixed(1)} us, on ${ex.on.toFixed(1)} us, idle ${ex.idle.toFixed(1)} us; ` +
  `on/off ${(ex.on / ex.off).toFixed(3)}, idle/off ${(ex.idle / ex.off).toFixed(3)}`);
console.log(`per-round p99 execution on/off: ${fmt(roundRatios)} (median ${median(roundRatios).toFixed(3)}); ` +
  `idle/off: ${fmt(idleRatios)} (median ${median(idleRatios).toFixed(3)})`);
console.log(`pooled p99 wake-up latency: off ${la.off.toFixed(1)} us, on ${la.on.toFixed(1)} us, idle ${la.idle.toFixed(1)} us`);
console.log(`outputs: ${out}`);
