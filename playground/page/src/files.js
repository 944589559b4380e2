// The culture's text in and out: the examples (editable) and the stdlib modules (read-only) in
// the file list, go to definition into a module and back, the share link and the download.
import { view, getText, setText, setReadOnly, toOffset, currentName } from "./editor.js";
import { checkIfStale } from "./check.js";
import { encode } from "./share.js";
import { state, FILES } from "./state.js";
import { $, h } from "./dom.js";

// The file list: the examples first, then the stdlib, each by path.
export function listFiles() {
  const select = $("example");
  for (const path of Object.keys(FILES).sort((a, b) => (a.startsWith("examples/") ? 0 : 1) - (b.startsWith("examples/") ? 0 : 1) || a.localeCompare(b))) {
    select.append(h("option", { value: path }, path));
  }
  select.value = "examples/seat.culture";
  select.addEventListener("change", () => { state.back = null; openFile(select.value); });
  $("back").addEventListener("click", goBack);
}

// `text`: the culture as it was when left for a module (goBack), else the file's.
function openFile(path, text = FILES[path]) {
  state.readOnly = !path.startsWith("examples/") && path !== "";
  setText(text);
  setReadOnly(state.readOnly);
  $("readonly-note").hidden = !state.readOnly;
  $("back").hidden = !state.back;
  if (state.back) $("back").textContent = `Back to ${state.back.path ? state.back.path.replace("examples/", "") : "your culture"}`;
  document.body.dataset.readonly = state.readOnly ? "1" : "";
}

// Go to definition (F12, or Ctrl/Cmd+click): the language server's, through the serve op
// `definition`. In the culture, the cursor moves there; into a stdlib module, the module opens
// read-only at it, and "Back" returns to the culture as it was (edits kept).
export function goToDefinition(v, pos) {
  if (!state.culture) return false;
  checkIfStale();
  const line = v.state.doc.lineAt(pos);
  const answer = state.culture.request({ op: "definition", line: line.number - 1, character: pos - line.from });
  const target = answer.ok ? answer.definition : null;
  if (!target) return false;
  const stdlib = target.uri.match(/\/stdlib\/(.+\.culture)$/);
  if (!target.uri.startsWith("untitled:")) {
    const file = stdlib && `stdlib/${decodeURIComponent(stdlib[1])}`;
    if (!file || !(file in FILES)) return false;
    if (!state.readOnly) state.back = { path: $("example").value, text: v.state.doc.toString(), at: pos };
    $("example").value = file;
    openFile(file);
  }
  const at = toOffset(view.state.doc, target.range.start);
  view.dispatch({ selection: { anchor: at, head: toOffset(view.state.doc, target.range.end) }, scrollIntoView: true });
  view.focus();
  document.body.dataset.definitions = String(Number(document.body.dataset.definitions || 0) + 1);
  return true;
}

function goBack() {
  const back = state.back;
  if (!back) return;
  state.back = null;
  $("example").value = back.path;
  openFile(back.path, back.text);
  view.dispatch({ selection: { anchor: Math.min(back.at, view.state.doc.length) }, scrollIntoView: true });
  view.focus();
}

export async function share() {
  const link = location.href.split("#")[0] + "#c=" + await encode(getText());
  window.history.replaceState(null, "", link);
  $("share-link").value = link;
  $("share-link").hidden = false;
  $("share-link").select();
  try { await navigator.clipboard.writeText(link); $("status").textContent = "link copied"; } catch { /* file:// may refuse */ }
}

export function download() {
  const blob = new Blob([getText()], { type: "text/plain" });
  const a = h("a", { href: URL.createObjectURL(blob), download: currentName() });
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}
