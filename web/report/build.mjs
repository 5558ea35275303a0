// Bundles the report page into one HTML template (dist/report-template.html): the script (src/main.js with
// Observable Plot, by esbuild) and the style sheet inline, and the marker @@SKYWEAVE_REPORT_DATA@@ where
// `skyweave report` puts the run's data. CMake embeds the template into the program (web/report/CMakeLists.txt).
// Usage: node build.mjs [OUT.html [SOURCE_DIR]]; CMake runs a copy of this file beside the build folder's own
// node_modules (npm ci there, so several build folders never share one), with SOURCE_DIR naming web/report.
import { build } from "esbuild";
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = process.argv[3] || dirname(fileURLToPath(import.meta.url));
const out = process.argv[2] || join(here, "dist", "report-template.html");
// packages resolve from this script's node_modules, wherever the sources are
const modules = join(dirname(fileURLToPath(import.meta.url)), "node_modules");
const result = await build({
  entryPoints: [join(here, "src", "main.js")],
  bundle: true,
  minify: true,
  format: "iife",
  target: "es2020",
  legalComments: "none",
  nodePaths: [modules],
  write: false,
});
// inline in <script>: a "</script" inside a string would end the element early
const js = result.outputFiles[0].text.replaceAll("</script", "<\\/script");
const css = readFileSync(join(here, "src", "report.css"), "utf8");
const template = readFileSync(join(here, "src", "template.html"), "utf8");
const html = template.replace("/*CSS*/", () => css).replace("/*JS*/", () => js);
if (!html.includes("@@SKYWEAVE_REPORT_DATA@@")) throw new Error("template lost its data marker");
mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, html);
console.log(`report template: ${out} (${html.length} bytes)`);
