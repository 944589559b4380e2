// What the page knows, shared by its modules: the engine and its last answers, and the page's
// own choices (edited agents, the draw's seed, the dialogue's step, the file left for a module).

// Filled in by the build (build.mjs): the examples and the stdlib, {path: text}.
// eslint-disable-next-line no-undef
export const FILES = PLAYGROUND_FILES;

export const state = {
  culture: null,   // the engine
  summary: null,   // the last successful check's culture summary
  graph: null,     // export json of the loaded culture
  agents: null,    // the agents answer (features, samples, drawn, strategies)
  edited: new Map(), // name -> spec of agents edited in the page
  drawSeed: 1,
  lastCheck: null, // {ms, diagnostics, loaded}
  checkedText: null, // the text of the last check (hover and completion read it)
  dialogue: null,  // the last play answer
  dialogueSvg: null, // its drawing, lit step by step
  step: 0,
  readOnly: false,
  back: null,      // the culture left for a stdlib module by go to definition: {path, text, at}
};
