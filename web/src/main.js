// The dashboard page: the form (form.js), the live stream (connection.js) into the plots, the 3D
// robot, the tool path and the tables. window.armbench exposes the views' state for the browser test.
import { api, connectStream, withToken } from "./connection.js";
import { RunForm } from "./form.js";
import { PathView } from "./path_view.js";
import { JointPlots } from "./plots.js";
import { RobotView } from "./robot_view.js";
import { MetricsTable, drawRuns } from "./tables.js";

const $ = (id) => document.getElementById(id);
const form = new RunForm();
const plots = new JointPlots($("plots"));
const robot = new RobotView($("robot-canvas"));
const path = new PathView($("path-canvas"));
const metrics = new MetricsTable();
let status = { state: "idle" };
let running = [];

async function fetchText(url) {
  const headers = {};
  const token = new URLSearchParams(location.search).get("token");
  if (token) headers.Authorization = `Bearer ${token}`;
  return (await fetch(url, { headers })).text();
}

async function refreshRuns() {
  const runs = (await api("/api/runs")).json;
  await drawRuns(runs, fetchText);
  return runs;
}

async function loadCase(name) {
  const d = await api(`/api/case?name=${encodeURIComponent(name)}`);
  if (!d.ok) return form.showError(d.json.field, d.json.error);
  const runs = (await api("/api/runs")).json.filter((r) => r.state === "finished" || r.state === "stopped");
  form.showCase(d.json, runs);
}

function startViews(controllers) {
  running = controllers;
  const voltageOf = controllers.includes("sfrbfnc") ? "sfrbfnc" : controllers[0];
  $("voltage-controller").innerHTML = controllers.map((c) => `<option ${c === voltageOf ? "selected" : ""}>${c}</option>`).join("");
  plots.reset(controllers, voltageOf);
  path.reset(controllers);
  metrics.reset();
}

async function start() {
  const body = form.request();
  if (!body) return;
  const controllers = body.controllers.length ? body.controllers : form.description.controllers;
  const r = await api("/api/run", body);
  if (!r.ok) return form.showError(r.json.field ?? "", r.json.error);
  shownRun = r.json.run_id;
  startViews(controllers);
}

let shownRun = null;

function showStatus(s) {
  status = s;
  // A run started elsewhere (another page, curl): show it from where it is.
  if ((s.state === "running" || s.state === "paused") && s.run_id !== shownRun && s.controllers) startViews(s.controllers);
  if (s.run_id) shownRun = s.run_id;
  const rate = s.wall_s > 0 ? ` (${(s.simulated_s / s.wall_s).toFixed(1)}x achieved)` : "";
  $("run-status").textContent = `${s.state}${s.run_id ? " " + s.run_id : ""}${s.speed ? `, ${s.speed}x requested${rate}` : ""}` +
    `${s.dropped ? `, ${s.dropped} messages dropped` : ""}`;
  const live = s.state === "running" || s.state === "paused";
  $("start").disabled = live;
  $("pause").disabled = !live;
  $("stop").disabled = !live;
  $("pause").textContent = s.state === "paused" ? "Resume" : "Pause";
  if (!live && s.state !== "idle") refreshRuns();
}

connectStream({
  "/armbench/joint_states": (m) => { if (m.controller === plots.voltageOf) robot.setJoints(m.position); },
  "/armbench/tracking_error": (m) => plots.onError(m),
  "/armbench/control_voltage": (m) => plots.onVoltage(m),
  "/armbench/tool_pose": (m) => path.onPose(m),
  "/armbench/cycle_metrics": (m) => metrics.onMetrics(m),
  "/armbench/run_status": showStatus,
}, (connected) => {
  $("connection").textContent = connected ? "connected" : "disconnected";
  $("connection").classList.toggle("ok", connected);
});

$("case").addEventListener("change", () => loadCase($("case").value));
$("start").addEventListener("click", start);
$("pause").addEventListener("click", () => api(status.state === "paused" ? "/api/resume" : "/api/pause", {}));
$("stop").addEventListener("click", () => api("/api/stop", {}));
$("voltage-controller").addEventListener("change", () => plots.reset(running, $("voltage-controller").value));

window.armbench = { plots, robot, path, metrics, get status() { return status; } };

(async () => {
  const cases = (await api("/api/cases")).json;
  $("case").innerHTML = cases.map((c) => `<option value="${c.name}">${c.name}</option>`).join("");
  await robot.load(withToken("robot.urdf"));
  await loadCase(cases[0].name);
  showStatus((await api("/api/status")).json);
  await refreshRuns();
})();
