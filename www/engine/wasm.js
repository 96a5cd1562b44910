// Compiling the page's WebAssembly, shared by the page (fallback) and its worker.

/** Compiles the wasm of a source: embedded as base64 (the offline file) or fetched. */
export async function compileWasm(source) {
  if (source.base64) {
    const text = atob(source.base64);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; i += 1) bytes[i] = text.charCodeAt(i);
    return WebAssembly.compile(bytes);
  }
  return WebAssembly.compileStreaming(fetch(source.url));
}
