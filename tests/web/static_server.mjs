// A throwaway static http server on 127.0.0.1 for the browser tests: URL prefix -> folder.
// Pages must come over http (WASM fetches are blocked from file://).
import { createReadStream, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { extname, join, normalize } from 'node:path';

const types = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.wasm': 'application/wasm',
  '.bundle': 'application/octet-stream', '.gz': 'application/gzip',
};

// mounts: { '/web/': '/abs/dir', ... }. Resolves to { url, close() }.
export function serve(mounts) {
  const server = createServer((request, response) => {
    const path = decodeURIComponent(new URL(request.url, 'http://x').pathname);
    const prefix = Object.keys(mounts).find((p) => path.startsWith(p));
    const rest = prefix ? normalize(path.slice(prefix.length)) : '';
    if (!prefix || rest.startsWith('..')) {
      response.writeHead(404).end('not found');
      return;
    }
    const file = join(mounts[prefix], rest);
    try {
      if (!statSync(file).isFile()) throw new Error('not a file');
    } catch {
      response.writeHead(404).end('not found');
      return;
    }
    response.writeHead(200, { 'Content-Type': types[extname(file)] || 'text/plain' });
    createReadStream(file).pipe(response);
  });
  return new Promise((resolve) => {
    server.listen(0, '127.0.0.1', () => resolve({
      url: `http://127.0.0.1:${server.address().port}`,
      close: () => new Promise((done) => server.close(done)),
    }));
  });
}
