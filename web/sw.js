// Offline support for fracride: network first (a rebuilt app is picked up at once), the cache
// when the network fails. index.html does not register this worker when the URL has #dev.
const CACHE = 'fracride-v2';
const FILES = [
  './',
  './index.html',
  './fracride.js',
  './fracride_bg.wasm',
  './compute-worker.js',
  './fracride-worker.js',
  './fracride-worker_bg.wasm',
  './manifest.json',
  './favicon.svg',
];

self.addEventListener('install', (event) => {
  event.waitUntil(caches.open(CACHE).then((cache) => cache.addAll(FILES)));
});

self.addEventListener('fetch', (event) => {
  event.respondWith(
    fetch(event.request)
      .then((response) => {
        const copy = response.clone();
        caches.open(CACHE).then((cache) => cache.put(event.request, copy));
        return response;
      })
      .catch(() => caches.match(event.request)),
  );
});
