// Builds the playground into one HTML file: the page's code and CodeMirror bundled by esbuild,
// the WebAssembly module's glue (its .wasm inside, SINGLE_FILE), the examples and the stdlib.
//   node build.mjs SOURCE_DIR GLUE_JS OUT_HTML   (run by CMake: playground/CMakeLists.txt)
import * as esbuild from "esbuild";
import fs from "node:fs";
import path from "node:path";

const [root, gluePath, out] = process.argv.slice(2);
if (!out) {
  console.error("usage: node build.mjs SOURCE_DIR GLUE_JS OUT_HTML");
  process.exit(2);
}
const here = path.dirname(new URL(import.meta.url).pathname);

// The examples and the stdlib, by path relative to the source tree.
const files = {};
function collect(dir) {
  for (const entry of fs.readdirSync(path.join(root, dir), { withFileTypes: true })) {
    const rel = path.join(dir, entry.name);
    if (entry.isDirectory()) collect(rel);
    else if (entry.name.endsWith(".culture")) files[rel] = fs.readFileSync(path.join(root, rel), "utf8");
  }
}
collect("examples");
collect("stdlib");

async function bundle(entry, define) {
  const result = await esbuild.build({
    entryPoints: [path.join(here, "src", entry)], bundle: true, format: "iife", minify: true,
    write: false, target: "chrome110", define, legalComments: "none",
  });
  return result.outputFiles[0].text;
}

// Inside <script>, "</script" would end the element: written as "<\/script" (the same string).
const inline = (js) => js.replace(/<\/(script)/gi, "<\\/$1").replace(/<!--/g, "<\\!--");

const worker = await bundle("study_worker.js", {});
const app = await bundle("main.js", {
  PLAYGROUND_FILES: JSON.stringify(files),
  PLAYGROUND_WORKER: JSON.stringify(worker),
});
const glue = fs.readFileSync(gluePath, "utf8");
const page = fs.readFileSync(path.join(here, "template.html"), "utf8")
  .replace("/*STYLE*/", () => fs.readFileSync(path.join(here, "style.css"), "utf8"))
  .replace("/*GLUE*/", () => inline(glue))
  .replace("/*APP*/", () => inline(app));
fs.writeFileSync(out + ".tmp", page);
fs.renameSync(out + ".tmp", out);
console.log(`${out}: ${(page.length / 1e6).toFixed(2)} MB (module ${(glue.length / 1e6).toFixed(2)} MB, ` +
  `page code ${(app.length / 1e3).toFixed(0)} kB, ${Object.keys(files).length} files)`);
