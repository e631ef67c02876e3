// A plain static server for dist/, mounted under a sub-path (as on a course web server), so the
// browser tests and the benchmark see exactly what a student gets. No caching tricks, no SPA fallback.
// With `gzip`, text files go out gzip-compressed to clients that accept it, as GitHub Pages serves them.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.png': 'image/png',
  '.json': 'application/json',
  '.ico': 'image/x-icon',
  '.webmanifest': 'application/manifest+json',
};

/** Types a static host compresses (fonts and images are compressed already). */
const COMPRESSIBLE = /^(text\/|application\/(json|manifest\+json)|image\/svg)/;

/**
 * Serves `dir` at `http://127.0.0.1:<port><base>`; resolves to { url, close }. `gzip`: compress
 * text responses. `dir` may be a function returning the directory to serve now (the deploy test
 * switches builds under an open tab).
 */
export function serve(dir, base = '/course/orientation/', port = 0, { gzip = false } = {}) {
  const dirNow = typeof dir === 'function' ? dir : () => dir;
  const server = http.createServer((req, res) => {
    const root = path.resolve(dirNow());
    const url = new URL(req.url ?? '/', 'http://x');
    if (!url.pathname.startsWith(base)) {
      res.writeHead(404).end('not found');
      return;
    }
    let rel = decodeURIComponent(url.pathname.slice(base.length)) || 'index.html';
    if (rel.endsWith('/')) rel += 'index.html';
    const file = path.join(root, path.normalize(rel));
    if (!file.startsWith(path.resolve(root))) {
      res.writeHead(403).end();
      return;
    }
    fs.readFile(file, (err, data) => {
      if (err) {
        res.writeHead(404).end('not found');
        return;
      }
      const type = TYPES[path.extname(file)] ?? 'application/octet-stream';
      if (gzip && COMPRESSIBLE.test(type) && /\bgzip\b/.test(req.headers['accept-encoding'] ?? '')) {
        res.writeHead(200, { 'content-type': type, 'content-encoding': 'gzip', vary: 'Accept-Encoding' });
        res.end(zlib.gzipSync(data, { level: 6 }));
        return;
      }
      res.writeHead(200, { 'content-type': type });
      res.end(data);
    });
  });
  return new Promise((resolve) => {
    server.listen(port, '127.0.0.1', () => {
      const { port: p } = server.address();
      resolve({ url: `http://127.0.0.1:${p}${base}`, close: () => new Promise((r) => server.close(r)) });
    });
  });
}

// node tests/browser/server.mjs [port] [dir] [--gzip]
if (import.meta.url === `file://${process.argv[1]}`) {
  const args = process.argv.slice(2).filter((a) => a !== '--gzip');
  const gzip = process.argv.includes('--gzip');
  const port = Number(args[0] ?? 4173);
  const root = path.resolve(args[1] ?? 'dist');
  serve(root, '/course/orientation/', port, { gzip }).then(({ url }) => console.log(`serving ${root} at ${url}${gzip ? ' (gzip)' : ''}`));
}
