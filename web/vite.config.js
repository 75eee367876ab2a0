// Plain ES modules, no framework. The server serves the bundle at "/"; CMake passes --outDir.
import { defineConfig } from 'vite';

export default defineConfig({
  base: '/',
  build: {
    outDir: process.env.MCOP_WEB_OUT || 'dist',
    emptyOutDir: true,
    target: 'es2020',
    // three.js alone is ~600 kB minified; the mesh loaders are split off and loaded on demand.
    chunkSizeWarningLimit: 1200,
    reportCompressedSize: false,
  },
  server: {
    // `npm run dev` against a running `sandbox serve` (default port 8080).
    proxy: { '/api': { target: process.env.MCOP_SANDBOX_URL || 'http://127.0.0.1:8080', changeOrigin: true } },
  },
});
