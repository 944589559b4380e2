// Completion in the editor: the language server's own (compiler/lsp/src/completion.cpp), asked
// through the serve op `complete` at the cursor: keywords, the culture's names (features,
// arguments, motions, values, helpers, templates), those of the modules it imports (the stdlib),
// those of the modules it does not import with the `import` they need, and, after `import`,
// the modules there are. Nothing is decided here but where the word
// being typed starts.
import { autocompletion } from "@codemirror/autocomplete";

// LSP CompletionItemKind -> CodeMirror's completion types (icons).
const TYPES = { 3: "function", 5: "property", 7: "class", 9: "namespace", 12: "constant",
  14: "keyword", 15: "function", 20: "enum", 23: "variable" };

// Whether the end of a line's text is inside a string or a line comment, where no name is
// typed (strings do not span lines; `\"` is an escaped quote).
function inTextOrComment(before) {
  let quoted = false;
  for (let i = 0; i < before.length; i++) {
    const c = before[i];
    if (quoted && c === "\\") i++;
    else if (c === '"') quoted = !quoted;
    else if (!quoted && c === "/" && before[i + 1] === "/") return true;
  }
  return quoted;
}

// A completion that brings its LSP additionalTextEdits (a stdlib helper's `import` line): the
// name and the edits in one change, one undo step.
function withEdits(edits) {
  return (view, completion, from, to) => {
    const doc = view.state.doc;
    const at = (p) => { const l = doc.line(Math.min(doc.lines, p.line + 1)); return Math.min(l.to, l.from + p.character); };
    const extra = edits.map((e) => ({ from: at(e.range.start), to: at(e.range.end), insert: e.newText }));
    const before = extra.filter((e) => e.to <= from).reduce((n, e) => n + e.insert.length - (e.to - e.from), 0);
    view.dispatch({
      changes: [...extra, { from, to, insert: completion.label }],
      selection: { anchor: from + before + completion.label.length },
      scrollIntoView: true, userEvent: "input.complete",
    });
  };
}

// `request(line, character)` answers the op for the current text (the page checks it first).
export function cultureCompletion(request) {
  const source = (context) => {
    const line = context.state.doc.lineAt(context.pos);
    const before = line.text.slice(0, context.pos - line.from);
    if (inTextOrComment(before)) return null;
    // A module name (`import std.co`) is one word with its dots; elsewhere a name.
    const dotted = /^\s*import\s+[A-Za-z0-9_.]*$/.test(before);
    const typed = before.match(dotted ? /[A-Za-z0-9_.]*$/ : /[A-Za-z0-9_]*$/)[0];
    const from = context.pos - typed.length;
    // Unasked, only on a name being typed or after a `.`: not on a number.
    if (!context.explicit && (/^[0-9]/.test(typed) || (!typed && !before.endsWith(".")))) return null;
    const answer = request(line.number - 1, context.pos - line.from);
    if (!answer?.ok || !answer.completion) return null;
    return {
      from,
      options: answer.completion.items.map((i) => ({ label: i.label, type: TYPES[i.kind] || "text", detail: i.detail,
        ...(i.additionalTextEdits ? { apply: withEdits(i.additionalTextEdits) } : {}) })),
      validFor: dotted ? /^[A-Za-z0-9_.]*$/ : /^[A-Za-z0-9_]*$/,
    };
  };
  // Its keymap (arrows, Enter to accept, Escape) comes with it, before the editor's own.
  return autocompletion({ override: [source], activateOnTyping: true });
}
