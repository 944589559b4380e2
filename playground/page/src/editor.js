// The CodeMirror editor: built once with the page's extensions (check.js gives the live check,
// hover and completion; files.js go to definition), its text, and read-only for stdlib modules.
import { EditorView, keymap, lineNumbers, highlightActiveLine, drawSelection } from "@codemirror/view";
import { EditorState, Compartment } from "@codemirror/state";
import { defaultKeymap, history, historyKeymap } from "@codemirror/commands";
import { syntaxHighlighting, defaultHighlightStyle, bracketMatching } from "@codemirror/language";
import { lintGutter } from "@codemirror/lint";
import { cultureLanguage } from "./language.js";
import { cultureCompletion } from "./completion.js";
import { $ } from "./dom.js";

export let view = null;

// A stdlib module is shown read-only (the editor takes no edits); the examples are editable.
const editable = new Compartment();

// definition(view, pos) -> whether it moved (F12, Ctrl/Cmd+click); hover: an extension;
// complete(line, character) -> the serve op's answer; changed(): after every edit.
export function createEditor(parent, { definition, hover, complete, changed }) {
  view = new EditorView({
    parent,
    state: EditorState.create({
      doc: "",
      extensions: [
        lineNumbers(), history(), drawSelection(), highlightActiveLine(), bracketMatching(),
        keymap.of([{ key: "F12", run: (v) => definition(v, v.state.selection.main.head) }, ...defaultKeymap, ...historyKeymap]),
        EditorView.domEventHandlers({
          mousedown: (e, v) => {
            if (!(e.ctrlKey || e.metaKey)) return false;
            const pos = v.posAtCoords({ x: e.clientX, y: e.clientY });
            if (pos === null || !definition(v, pos)) return false;
            e.preventDefault();
            return true;
          },
        }),
        cultureLanguage,
        syntaxHighlighting(defaultHighlightStyle), lintGutter(), hover, cultureCompletion(complete),
        editable.of(EditorState.readOnly.of(false)),
        EditorView.updateListener.of((u) => { if (u.docChanged) changed(); }),
        EditorView.theme({ "&": { height: "100%" }, ".cm-scroller": { fontFamily: "ui-monospace, monospace" } }),
      ],
    }),
  });
  return view;
}

// A protocol position {line, character} (from 0) as an offset into the document.
export function toOffset(doc, pos) {
  const line = doc.line(Math.min(doc.lines, pos.line + 1));
  return Math.min(line.to, line.from + pos.character);
}

export const getText = () => view.state.doc.toString();

export function setText(text) {
  view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
}

export function setReadOnly(readOnly) {
  view.dispatch({ effects: editable.reconfigure(EditorState.readOnly.of(readOnly)) });
}

// The file name the compiler is told: an example's own, else playground.culture.
export function currentName() {
  const name = $("example").value;
  return name.startsWith("examples/") ? name.slice("examples/".length) : "playground.culture";
}
