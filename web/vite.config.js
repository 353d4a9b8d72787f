// The viewer must open from the file system (file://) as well as from a server. Browsers refuse module
// scripts and crossorigin requests from file:// pages, so the build is one classic (IIFE) script loaded with
// `defer`, with relative asset paths and no crossorigin attributes. The mission log itself comes from
// mission.js (a classic script that sets window.RAMPART_MISSION), see docs/viewer.md.
import { defineConfig } from 'vite';

export default defineConfig({
  base: './',
  build: {
    outDir: 'dist',
    assetsDir: 'assets',
    modulePreload: false,
    target: 'es2020',
    chunkSizeWarningLimit: 2000,
    rollupOptions: {
      output: {
        format: 'iife',
        inlineDynamicImports: true,
        entryFileNames: 'assets/viewer.js',
        assetFileNames: 'assets/[name][extname]',
      },
    },
  },
  plugins: [
    {
      name: 'classic-script-for-file-urls',
      enforce: 'post',
      transformIndexHtml(html) {
        return html.replace(/<script type="module" crossorigin/g, '<script defer').replace(/ crossorigin/g, '');
      },
    },
  ],
});
