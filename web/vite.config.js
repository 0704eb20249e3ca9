// The monitor UI's build: plain ES modules bundled by Vite into static files that the
// cadmus process serves. Relative paths ('./'), so the UI works under any URL prefix.
// `npm run dev` serves the sources and forwards /api to a running monitor, whose address
// is in CADMUS_MONITOR_URL (default http://127.0.0.1:8080).
import { defineConfig } from 'vite';

const monitor = process.env.CADMUS_MONITOR_URL || 'http://127.0.0.1:8080';

export default defineConfig({
  base: './',
  build: {
    outDir: process.env.CADMUS_WEB_OUT || 'dist',
    emptyOutDir: true,
    chunkSizeWarningLimit: 1000, // three.js alone is about 600 kB
  },
  server: {
    proxy: {
      // The monitor takes commands only from its own origin: the proxy speaks as that.
      '/api': { target: monitor, changeOrigin: true, headers: { origin: monitor } },
    },
  },
});
