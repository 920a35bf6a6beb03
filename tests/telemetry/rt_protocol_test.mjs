// armbench-rt --telemetry on the virtual card through the npm Foxglove client
// (@foxglove/ws-protocol): every advertised channel subscribed, more than a second of samples at
// the advertised rate (200 Hz) with none missing (consecutive sample indices), the final status
// and metrics; a parameter change while the run goes is refused with its reason; with
// --telemetry-hold, between runs a client's next run is checked (a bad value names its field)
// and runs with its parameters, and a stop signal while idle ends armbench-rt with 0; a bind
// beyond loopback without --token is a usage error (exit 2). Starts exactly one armbench-rt at a
// time and stops it by its pid.
// Usage: node rt_protocol_test.mjs ARMBENCH_RT SOURCE_DIR SCRATCH_DIR
import assert from "node:assert/strict";
import { mkdirSync, rmSync, writeFileSync, readFileSync } from "node:fs";
import { spawn, spawnSync } from "node:child_process";
import { join } from "node:path";
import { sleep, waitFor, webRequire } from "../dashboard/serve_process.mjs";

const [exe, sourceDir, scratch] = process.argv.slice(2);
const require = webRequire(sourceDir);
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const WebSocket = require("ws");

rmSync(scratch, { recursive: true, force: true });
mkdirSync(scratch, { recursive: true });
let checks = 0;
const check = (cond, what) => { assert.ok(cond, what); ++checks; };

// The virtual card's robot rests at Case 2's start pose (tests/hw/rt_process.hpp).
const card = join(scratch, "card.yaml");
writeFileSync(card, `urdf: ${sourceDir}/models/rvm1_slide.urdf\nactuators: ${sourceDir}/models/rvm1_slide.actuators.yaml\n` +
  "initial_position: [-430.0, 60.83, 57.84, -1.55, -56.28, 0.0]\n");
const env = { ...process.env, ARMBENCH_VPCI8136_CONFIG: card };
// The shipped rt.yaml with the tracking-error, overrun and encoder-jump limits relaxed (as
// hw/tools/measure_jitter does the first two):
// a stall of the loaded test machine must not trip the run whose stream is under test.
const rtYaml = join(scratch, "rt.yaml");
writeFileSync(rtYaml, readFileSync(join(sourceDir, "hw/config/rt.yaml"), "utf8")
  .replace(/max_tracking_error: [0-9.]+/g, "max_tracking_error: 100000")
  .replace(/max_consecutive_overruns: [0-9]+/g, "max_consecutive_overruns: 1000000")
  .replace(/max_speed: [0-9.]+/g, "max_speed: 1000000")
  .replace(/actuators: \.\.\/\.\.\/models\//g, `actuators: ${sourceDir}/models/`));
const base = ["--config", rtYaml, join(sourceDir, "experiments/case2.yaml"), "--controller", "pid", "--fresh"];

/// armbench-rt with --telemetry in the background: resolves once it prints its address.
function startRt(args) {
  return new Promise((resolve, reject) => {
    const proc = spawn(exe, [...base, ...args, "--telemetry", "--telemetry-port", "0"], { env, stdio: ["ignore", "pipe", "pipe"] });
    let out = "", err = "";
    const exited = new Promise((r) => proc.on("exit", (code, signal) => r({ code, signal })));
    proc.stderr.on("data", (d) => { err += d; });
    proc.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/telemetry listening on (http:\/\/[^\s]+:(\d+)\/)/);
      if (m) resolve({ url: m[1], port: Number(m[2]), pid: proc.pid, exited, stderr: () => err });
    });
    proc.on("exit", (code) => reject(new Error(`armbench-rt exited (${code}) before listening: ${err}`)));
  });
}

function subscriber(url) {
  const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
  const s = { client, topics: new Map(), count: {}, messages: [], channels: [], info: null };
  client.on("serverInfo", (info) => { s.info = info; });
  client.on("advertise", (channels) => {
    s.channels = channels;
    for (const ch of channels) s.topics.set(client.subscribe(ch.id), ch.topic);
  });
  client.on("message", ({ subscriptionId, timestamp, data }) => {
    const topic = s.topics.get(subscriptionId);
    s.count[topic] = (s.count[topic] ?? 0) + 1;
    s.messages.push({ topic, at: performance.now(), timestamp, msg: JSON.parse(new TextDecoder().decode(data)) });
  });
  return s;
}

async function streamsEveryChannelAtTheAdvertisedRate() {
  const rt = await startRt(["--duration", "4", "--out", join(scratch, "out")]);
  try {
    const s = subscriber(`ws://127.0.0.1:${rt.port}/`);
    await waitFor("advertise", () => s.topics.size === 6, 20000);
    check(s.info.name === "armbench-rt" && Number(s.info.metadata.max_stream_rate_hz) === 200, `serverInfo: ${JSON.stringify(s.info)}`);
    await waitFor("the run", () => (s.count["/armbench/joint_states"] ?? 0) > 20, 30000);
    const refused = await fetch(`${rt.url}api/run`, { method: "POST", body: JSON.stringify({ parameters: { "pid.kp": [3, 3, 3, 3, 3, 3] } }) });
    const body = await refused.json();
    check(refused.status === 409 && /in progress.*between runs.*0 V/.test(body.error), `a change mid-run refused: ${refused.status} ${body.error}`);
    const end = await rt.exited;
    check(end.code === 0, `armbench-rt exit ${end.code}: ${rt.stderr()}`);
    for (const ch of s.channels) check((s.count[ch.topic] ?? 0) > 0, `messages on ${ch.topic}`);
    const js = s.messages.filter((m) => m.topic === "/armbench/joint_states");
    const seconds = (js.at(-1).at - js[0].at) / 1000;
    const rate = (js.length - 1) / seconds;
    console.log(`joint_states: ${js.length} messages in ${seconds.toFixed(2)} s wall = ${rate.toFixed(1)} Hz (advertised 200 Hz)`);
    check(seconds >= 1.0, `more than 1 s of data (${seconds} s)`);
    check(rate >= 0.8 * 200 && rate <= 1.2 * 200, `${rate} Hz within 20 % of 200 Hz`);
    check(js.every((m, i) => i === 0 || m.msg.k === js[i - 1].msg.k + 1), "consecutive sample indices: nothing dropped");
    check(js.every((m, i) => i === 0 || m.timestamp > js[i - 1].timestamp), "timestamps increase");
    const tool = s.messages.filter((m) => m.topic === "/armbench/tool_pose");
    check(tool.every((m) => Number.isFinite(m.msg.measured.x) && Number.isFinite(m.msg.reference.z)), "tool points finite");
    const status = s.messages.filter((m) => m.topic === "/armbench/run_status").map((m) => m.msg);
    const last = status.at(-1);
    check(status.some((m) => m.state === "running") && last.state === "finished", `status running -> ${last.state}`);
    check(last.ring_dropped === 0 && last.dropped === 0 && last.execution_max_us > 0, `final status: ${JSON.stringify(last)}`);
    const metrics = s.messages.filter((m) => m.topic === "/armbench/cycle_metrics").at(-1).msg;
    const file = readFileSync(join(scratch, "out", "metrics.csv"), "utf8");
    check(metrics.rows.length >= 6 && metrics.rows.every((r) => file.includes(`,${r.channel},`)), "the final metrics are metrics.csv's rows");
    s.client.close();
  } finally {
    if ((await Promise.race([rt.exited, sleep(0).then(() => null)])) === null) process.kill(rt.pid, "SIGTERM");
  }
}

const post = async (url, body) => {
  const r = await fetch(`${url}api/run`, { method: "POST", body: typeof body === "string" ? body : JSON.stringify(body) });
  return { status: r.status, json: await r.json() };
};
const state = async (url) => (await (await fetch(`${url}api/status`)).json());

async function holdTakesTheNextRunBetweenRuns() {
  const rt = await startRt(["--duration", "1.5", "--out", join(scratch, "hold"), "--telemetry-hold"]);
  try {
    let r = await post(rt.url, {});
    check(r.status === 409 && /in progress/.test(r.json.error), `mid-run: ${r.status} ${r.json.error}`);
    const first = await waitFor("the first run to end", async () => { const s = await state(rt.url); return s.state !== "running" && s.state !== "idle" ? s : null; }, 30000);
    check(first.state === "finished", `the first run: ${JSON.stringify(first)} ${rt.stderr()}`);
    r = await post(rt.url, { parameters: { "pid.kp": [-1, 2, 2, 2, 2, 2] } });
    check(r.status === 400 && r.json.field === "pid.kp" && /must be in/.test(r.json.error), `kp -1 between runs: ${r.status} ${JSON.stringify(r.json)}`);
    r = await post(rt.url, { parameters: {}, colour: "red" });
    check(r.status === 400 && r.json.field === "colour", `unknown field: ${JSON.stringify(r.json)}`);
    check((await post(rt.url, "{oops")).status === 400, "malformed JSON: 400");
    r = await post(rt.url, { parameters: { "pid.kp": [3, 3, 3, 3, 3, 3] } });
    check(r.status === 200 && r.json.out === join(scratch, "hold-2"), `the next run accepted: ${JSON.stringify(r.json)}`);
    check((await post(rt.url, {})).status === 409, "a second request while it goes: 409");
    await waitFor("the second run to end", async () => {
      const s = await state(rt.url);
      return s.output === join(scratch, "hold-2") && s.state === "finished";
    }, 30000);
    const manifest = JSON.parse(readFileSync(join(scratch, "hold-2", "manifest.json"), "utf8"));
    check(manifest.overrides.includes("parameters.pid.kp=[3,3,3,3,3,3]"), `its parameters: ${manifest.overrides}`);
  } finally {
    process.kill(rt.pid, "SIGTERM");
  }
  const end = await rt.exited;
  check(end.code === 0, `SIGTERM between runs: exit ${end.code} ${rt.stderr()}`);
}

function exposureRule() {
  const r = spawnSync(exe, [...base, "--out", join(scratch, "open"), "--telemetry", "--telemetry-bind", "0.0.0.0"], { env, encoding: "utf8", timeout: 20000 });
  check(r.status === 2 && /--token/.test(r.stderr), `--telemetry-bind 0.0.0.0 without --token: exit ${r.status}, ${r.stderr.trim()}`);
}

await streamsEveryChannelAtTheAdvertisedRate();
await holdTakesTheNextRunBetweenRuns();
exposureRule();
console.log(`rt protocol test: ${checks} checks passed`);
process.exit(0);
