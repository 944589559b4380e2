// The WebAssembly module (culture_wasm.js, a global createCulture() from Emscripten's
// MODULARIZE) behind one call: request(object) -> answer object, the protocol of
// `culture serve` (compiler/driver/SERVE.md).
export async function loadCulture() {
  // eslint-disable-next-line no-undef
  const module = await createCulture({ print: () => {}, printErr: (t) => console.warn(t) });
  const call = module.cwrap("culture_request", "string", ["string"]);
  return { request: (req) => JSON.parse(call(JSON.stringify(req))) };
}
