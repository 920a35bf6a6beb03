// armbench serve through the npm Foxglove client (@foxglove/ws-protocol, the one Foxglove's own
// tools use): every advertised channel subscribed and received at the advertised rate for more
// than a second; pause / resume / stop; the achieved speed with 10 and 50 clients against one
// client, side by side; and the security rules (token, bind, malformed and oversized input, path
// traversal). Usage: node protocol_test.mjs ARMBENCH SOURCE_DIR SCRATCH_DIR
import assert from "node:assert/strict";
import { rmSync, readFileSync, mkdirSync } from "node:fs";
import { spawnSync } from "node:child_process";
import net from "node:net";
import { join } from "node:path";
import { startServe, sleep, waitFor, webRequire } from "./serve_process.mjs";

const [exe, sourceDir, scratch] = process.argv.slice(2);
const require = webRequire(sourceDir);
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const WebSocket = require("ws");

rmSync(scratch, { recursive: true, force: true });
mkdirSync(scratch, { recursive: true });
const runs = join(scratch, "runs");
let checks = 0;
const check = (cond, what) => { assert.ok(cond, what); ++checks; };

async function api(base, path, body, headers = {}) {
  const init = body === undefined ? { headers } : { method: "POST", headers: { "Content-Type": "application/json", ...headers }, body: typeof body === "string" ? body : JSON.stringify(body) };
  const res = await fetch(base + path.replace(/^\//, ""), init);
  return { status: res.status, json: await res.json().catch(() => null) };
}

/// A Foxglove client subscribed to every channel; counts per topic and keeps the decoded messages.
function subscriber(url, keep = true) {
  const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
  const s = { client, topics: new Map(), count: {}, messages: [], statuses: [], channels: [] };
  client.on("advertise", (channels) => {
    s.channels = channels;
    for (const ch of channels) s.topics.set(client.subscribe(ch.id), ch.topic);
  });
  client.on("status", (m) => s.statuses.push(m));
  client.on("message", ({ subscriptionId, timestamp, data }) => {
    const topic = s.topics.get(subscriptionId);
    s.count[topic] = (s.count[topic] ?? 0) + 1;
    if (keep) s.messages.push({ topic, at: performance.now(), timestamp, msg: JSON.parse(new TextDecoder().decode(data)) });
  });
  s.opened = new Promise((r) => client.on("open", r));
  s.closed = new Promise((r) => client.on("close", r));
  return s;
}

async function finished(base) {
  return waitFor("the run to end", async () => {
    const s = (await api(base, "/api/status")).json;
    return ["finished", "stopped", "failed"].includes(s.state) ? s : null;
  }, 120000);
}

async function everyChannelAtTheAdvertisedRate(base, wsUrl) {
  const s = subscriber(wsUrl);
  await waitFor("advertise", () => s.topics.size === 6);
  check(s.channels.every((c) => c.encoding === "json" && JSON.parse(c.schema).type === "object"), "json channels with JSON schemas");
  const r = await api(base, "/api/run", { case: "case2", controllers: ["sofc", "sfrbfnc"], cycles: 3, speed: 5 });
  check(r.status === 200, `run started: ${JSON.stringify(r.json)}`);
  const end = await finished(base);
  check(end.state === "finished", `run finished: ${JSON.stringify(end)}`);
  for (const ch of s.channels) check((s.count[ch.topic] ?? 0) > 0, `messages on ${ch.topic}`);
  const rate = end.stream_rate_hz;
  for (const controller of ["sofc", "sfrbfnc"]) {
    const js = s.messages.filter((m) => m.topic === "/armbench/joint_states" && m.msg.controller === controller);
    const seconds = (js.at(-1).at - js[0].at) / 1000;
    const measured = (js.length - 1) / seconds;
    console.log(`joint_states ${controller}: ${js.length} messages in ${seconds.toFixed(2)} s wall = ${measured.toFixed(1)} Hz (advertised ${rate} Hz)`);
    check(seconds >= 1.0, `${controller}: more than 1 s of data (${seconds} s)`);
    check(measured >= 0.8 * rate && measured <= 1.2 * rate, `${controller}: ${measured} Hz within 20 % of ${rate} Hz`);
    const ts = js.map((m) => m.timestamp);
    check(ts.every((t, i) => i === 0 || t > ts[i - 1]), `${controller}: timestamps increase`);
    const metrics = s.messages.filter((m) => m.topic === "/armbench/cycle_metrics" && m.msg.controller === controller);
    check(metrics.length === 3 && metrics.every((m, i) => m.msg.cycle === i + 1), `${controller}: metrics of cycles 1..3`);
  }
  s.client.close();
}

async function pauseResumeStop(base) {
  await api(base, "/api/run", { case: "case2", controllers: ["sofc"], cycles: 20, speed: 2 });
  await waitFor("progress", async () => (await api(base, "/api/status")).json.simulated_s > 0.2);
  check((await api(base, "/api/run", { case: "case2" })).status === 409, "a second run while one goes: 409");
  check((await api(base, "/api/pause", {})).json.state === "paused", "paused");
  await sleep(300);
  const a = (await api(base, "/api/status")).json.simulated_s;
  await sleep(500);
  const b = (await api(base, "/api/status")).json.simulated_s;
  check(a === b, `no simulation while paused (${a} -> ${b})`);
  await api(base, "/api/resume", {});
  await waitFor("progress after resume", async () => (await api(base, "/api/status")).json.simulated_s > b + 0.2);
  check((await api(base, "/api/speed", { speed: 20 })).status === 200, "speed changed");
  check((await api(base, "/api/stop", {})).status === 200, "stop accepted");
  const end = await finished(base);
  check(end.state === "stopped", `stopped: ${end.state}`);
  const manifest = JSON.parse(readFileSync(join(runs, end.run_id, "manifest.json")));
  check(manifest.stopped_early === true && manifest.armbench_output === "run", "the stopped run's manifest");
  check((await api(base, "/api/stop", {})).status === 409, "stop with nothing running: 409");
}

// One run at 10x; returns the achieved simulated s per wall s with `clients` extra subscribers.
async function achievedSpeed(base, wsUrl, clients) {
  const extra = Array.from({ length: clients }, () => subscriber(wsUrl, false));
  await Promise.all(extra.map((c) => waitFor("subscribe", () => c.topics.size === 6)));
  await api(base, "/api/run", { case: "case2", controllers: ["sofc", "sfrbfnc"], cycles: 4, speed: 10 });
  const end = await finished(base);
  const received = extra.map((c) => c.count["/armbench/joint_states"] ?? 0);
  extra.forEach((c) => c.client.close());
  check(received.every((n) => n > 100), `every one of ${clients} clients received the stream (min ${Math.min(...received)})`);
  return end.simulated_s / end.wall_s;
}

// Sends raw bytes (fetch would normalise the path) and returns the status line.
function rawRequest(port, text) {
  return new Promise((resolve) => {
    const sock = net.connect(port, "127.0.0.1", () => sock.write(text));
    let data = "";
    sock.on("data", (d) => { data += d; });
    sock.on("close", () => resolve(data.split("\r\n")[0]));
    sock.on("error", () => resolve(data.split("\r\n")[0]));
    setTimeout(() => sock.destroy(), 3000);
  });
}

async function inputValidation(base, port, wsUrl) {
  let r = await api(base, "/api/run", "{not json");
  check(r.status === 400 && /malformed JSON/.test(r.json.error), "malformed JSON: 400 with a message");
  r = await api(base, "/api/run", { case: "case2", colour: "red" });
  check(r.status === 400 && r.json.field === "colour", "unknown field: 400 naming it");
  r = await api(base, "/api/run", { case: "case2", parameters: { "sofc.gamma": [-1, 0.7, 0.7, 0.7, 0.7] } });
  check(r.status === 400 && r.json.field === "sofc.gamma", `gamma -1 refused: ${r.json.error}`);
  r = await api(base, "/api/run", JSON.stringify({ case: "case2", case_text: "x".repeat(70 * 1024) }));
  check(r.status === 413, `a 70 KiB body: 413 (${r.status})`);
  for (const path of ["/../CMakeLists.txt", "/%2e%2e/CMakeLists.txt", "/runs/../../CMakeLists.txt", "/runs/%2e%2e/%2e%2e/CMakeLists.txt", "/..%2fCMakeLists.txt"]) {
    const line = await rawRequest(port, `GET ${path} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n`);
    check(/ 404 /.test(line), `${path}: ${line}`);
  }
  check(/ 400 /.test(await rawRequest(port, "GARBAGE\r\n\r\n")), "a malformed request line: 400");
  const noProto = await new Promise((resolve) => {
    const ws = new WebSocket(wsUrl);
    ws.on("unexpected-response", (_req, res) => resolve(res.statusCode));
    ws.on("open", () => resolve("open"));
    ws.on("error", () => {});
  });
  check(noProto === 400, `a WebSocket without the subprotocol: ${noProto}`);
  // The Foxglove client sends only well-formed messages: a raw socket sends the bad ones.
  const probe = new WebSocket(wsUrl, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const statuses = [];
  probe.on("message", (d, binary) => { if (!binary) { const m = JSON.parse(d); if (m.op === "status") statuses.push(m); } });
  await new Promise((r) => probe.on("open", r));
  probe.send("{oops");
  probe.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 1, channelId: 99 }] }));
  probe.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 1, channelId: 1, extra: 1 }] }));
  probe.send(JSON.stringify({ op: "publish" }));
  await waitFor("four error statuses", () => statuses.length >= 4, 10000);
  check(statuses.every((m) => m.level === 2), "errors answered as status level 2");
  const closed = new Promise((r) => probe.on("close", r));
  probe.send("x".repeat(70 * 1024));
  await closed;
  check((await api(base, "/api/status")).status === 200, "a 70 KiB WebSocket message closes that client, the server lives");
}

async function tokenRules() {
  const token = "0123456789abcdef-test";
  const server = await startServe(exe, ["--runs", runs, "--token", token]);
  try {
    check((await api(server.url, "/api/status")).status === 401, "no token: 401");
    check((await api(server.url, "/api/status", undefined, { Authorization: "Bearer wrong-token-000000" })).status === 401, "wrong token: 401");
    check((await api(server.url, "/api/status", undefined, { Authorization: `Bearer ${token}` })).status === 200, "Bearer token: 200");
    check((await api(server.url, `/index.html?token=${token}`)).status !== 401, "?token= accepted");
    const wsStatus = await new Promise((resolve) => {
      const ws = new WebSocket(`ws://127.0.0.1:${server.port}/`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
      ws.on("unexpected-response", (_q, res) => resolve(res.statusCode));
      ws.on("open", () => resolve("open"));
      ws.on("error", () => {});
    });
    check(wsStatus === 401, `WebSocket without the token: ${wsStatus}`);
    const s = subscriber(`ws://127.0.0.1:${server.port}/?token=${token}`);
    await waitFor("advertise with the token", () => s.topics.size === 6);
    s.client.close();
  } finally {
    await server.stop();
  }
  const open = spawnSync(exe, ["serve", "--bind", "0.0.0.0", "--port", "0", "--runs", runs], { encoding: "utf8", timeout: 20000 });
  check(open.status === 1 && /--token/.test(open.stderr), `--bind 0.0.0.0 without --token: exit ${open.status}, ${open.stderr.trim()}`);
}

const server = await startServe(exe, ["--runs", runs]);
const wsUrl = `ws://127.0.0.1:${server.port}/`;
try {
  await everyChannelAtTheAdvertisedRate(server.url, wsUrl);
  await pauseResumeStop(server.url);
  const one = await achievedSpeed(server.url, wsUrl, 1);
  const ten = await achievedSpeed(server.url, wsUrl, 10);
  const fifty = await achievedSpeed(server.url, wsUrl, 50);
  console.log(`achieved speed at 10x requested: 1 client ${one.toFixed(2)}x, 10 clients ${ten.toFixed(2)}x, 50 clients ${fifty.toFixed(2)}x`);
  check(ten >= 0.9 * one, `10 clients keep >= 90 % of the 1-client speed (${ten} vs ${one})`);
  // The 50 clients decode their frames in this process, on the same cores as the server: on a
  // loaded 2-core machine they take CPU from the simulation (measured 0.79 of the 1-client speed
  // while the whole suite ran, 1.00 alone), which is not the stream blocking it.
  check(fifty >= 0.75 * one, `50 clients keep >= 75 % of the 1-client speed (${fifty} vs ${one})`);
  await inputValidation(server.url, server.port, wsUrl);
  await tokenRules();
} finally {
  const r = await server.stop();
  console.log(`serve (pid ${server.pid}) stopped: ${JSON.stringify(r)}`);
}
console.log(`protocol test: ${checks} checks passed`);
process.exit(0);
