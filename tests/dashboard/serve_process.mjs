// Starts `armbench serve` for a test and stops exactly that process, by its pid.
import { spawn } from "node:child_process";
import { createRequire } from "node:module";
import { join } from "node:path";

/// The npm packages of web/ (the tests live outside it; ESM does not read NODE_PATH).
export function webRequire(sourceDir) {
  return createRequire(join(sourceDir, "web", "package.json"));
}

/// Resolves with {url, port, pid, stop} once serve prints the address it listens on.
export function startServe(exe, args) {
  return new Promise((resolve, reject) => {
    const proc = spawn(exe, ["serve", "--port", "0", "--no-render", ...args], { stdio: ["ignore", "pipe", "pipe"] });
    let out = "", err = "";
    const exited = new Promise((r) => proc.on("exit", (code, signal) => r({ code, signal })));
    proc.stderr.on("data", (d) => { err += d; });
    proc.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/listening on (http:\/\/[^\s]+:(\d+)\/)/);
      if (!m) return;
      const stop = async () => {
        process.kill(proc.pid, "SIGTERM");
        const timer = setTimeout(() => process.kill(proc.pid, "SIGKILL"), 20000);
        const r = await exited;
        clearTimeout(timer);
        return r;
      };
      resolve({ url: m[1], port: Number(m[2]), pid: proc.pid, stop, stderr: () => err });
    });
    proc.on("exit", (code) => reject(new Error(`armbench serve exited (${code}) before listening: ${err}`)));
  });
}

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

export async function waitFor(what, predicate, timeoutMs = 60000) {
  const end = Date.now() + timeoutMs;
  for (;;) {
    const v = await predicate();
    if (v) return v;
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}`);
    await sleep(50);
  }
}
