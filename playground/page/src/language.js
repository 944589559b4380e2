// Highlighting of .culture text (grammar/Culture.g4's keywords, strings, numbers, comments) as a
// CodeMirror stream language: the diagnostics come from the compiler itself.
import { StreamLanguage } from "@codemirror/language";

const keywords = new Set(("culture module import accounting budget type feature cost default int " +
  "bool enum motion argument hypothesis fact attacks except below template def agent population " +
  "uniform require expect vs under wins by convinced conceded if then else implies or and not in " +
  "true false self other label unit phrase per_argument per_feature").split(" "));

export const cultureLanguage = StreamLanguage.define({
  name: "culture",
  token(stream) {
    if (stream.eatSpace()) return null;
    if (stream.match("//")) { stream.skipToEnd(); return "comment"; }
    if (stream.match(/^"(?:[^"\\]|\\.)*"?/)) return "string";
    if (stream.match(/^[0-9]+/)) return "number";
    if (stream.match(/^[A-Za-z_][A-Za-z0-9_]*/)) {
      const word = stream.current();
      if (keywords.has(word)) return "keyword";
      return /^[A-Z]/.test(word) ? "typeName" : "variableName";
    }
    stream.next();
    return null;
  },
  languageData: { commentTokens: { line: "//" } },
});
