// Bundles the dashboard page into one static directory (default ../build/release/web, or argv[2]):
// index.html, style.css, app.js (esbuild: the page, uPlot, three, urdf-loader and the Foxglove
// client in one file) and robot.urdf (the project's URDF, which the 3D view draws). The served
// page loads nothing from the network.
import { build } from "esbuild";
import { copyFileSync, mkdirSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const out = resolve(process.argv[2] ?? join(here, "..", "build", "release", "web"));
mkdirSync(out, { recursive: true });
await build({
  entryPoints: [join(here, "src", "main.js")],
  bundle: true,
  minify: true,
  format: "esm",
  target: ["es2020"],
  outfile: join(out, "app.js"),
  logLevel: "warning",
});
copyFileSync(join(here, "index.html"), join(out, "index.html"));
copyFileSync(join(here, "style.css"), join(out, "style.css"));
copyFileSync(join(here, "node_modules", "uplot", "dist", "uPlot.min.css"), join(out, "uPlot.min.css"));
copyFileSync(join(here, "..", "models", "rvm1_slide.urdf"), join(out, "robot.urdf"));
console.log(`dashboard page bundled into ${out}`);
