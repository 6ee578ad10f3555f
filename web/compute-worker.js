// The app's compute worker: loads the fracride-worker wasm (Trunk builds it beside the app
// as a no-modules script, which defines `wasm_bindgen`), whose start function takes the
// messages from then on. Paths are relative to this script, so the page works from any folder.
importScripts('fracride-worker.js');
wasm_bindgen('fracride-worker_bg.wasm').catch((error) => {
  // The page's `error` handler restarts the worker, and gives it up after a few tries.
  setTimeout(() => {
    throw new Error(`the compute worker's wasm could not be loaded: ${error}`);
  });
});
