#!/usr/bin/python3
"""Times read + perceive of a molecule file in WebAssembly in headless Chromium.

usage: run_chromium.py BUILD_DIR FILE [REPEATS]
  BUILD_DIR: the wasm tree's tests/bench/chem_wasm (bench_chem_web.js and .wasm)
  FILE:      the molecule file (uncompressed), e.g. the 1M-atom tile bench_chem writes to
             /tmp/sx3d_bench_chem/tiled_1aon_x17.cif

Serves chem_web.html, the module and FILE on 127.0.0.1, opens the page in headless Chromium,
waits for the page to POST its result to /result, prints that JSON and exits (1 on error).
"""
import http.server
import json
import os
import subprocess
import sys
import tempfile
import threading

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    build_dir, data_file = sys.argv[1], sys.argv[2]
    repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    data_name = os.path.basename(data_file)
    files = {
        '/chem_web.html': (os.path.join(HERE, 'chem_web.html'), 'text/html'),
        '/bench_chem_web.js': (os.path.join(build_dir, 'bench_chem_web.js'), 'text/javascript'),
        '/bench_chem_web.wasm': (os.path.join(build_dir, 'bench_chem_web.wasm'), 'application/wasm'),
        '/' + data_name: (data_file, 'application/octet-stream'),
    }
    result = {}
    done = threading.Event()

    class Handler(http.server.BaseHTTPRequestHandler):
        def log_message(self, *args):
            pass

        def do_GET(self):
            entry = files.get(self.path.split('?')[0])
            if not entry:
                self.send_error(404)
                return
            path, mime = entry
            self.send_response(200)
            self.send_header('Content-Type', mime)
            self.send_header('Content-Length', str(os.path.getsize(path)))
            self.end_headers()
            with open(path, 'rb') as f:
                while True:
                    chunk = f.read(1 << 20)
                    if not chunk:
                        break
                    self.wfile.write(chunk)

        def do_POST(self):
            body = self.rfile.read(int(self.headers.get('Content-Length', 0)))
            result['value'] = json.loads(body)
            self.send_response(204)
            self.end_headers()
            done.set()

    server = http.server.ThreadingHTTPServer(('127.0.0.1', 0), Handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    url = 'http://127.0.0.1:%d/chem_web.html?file=%s&repeats=%d' % (
        server.server_address[1], data_name, repeats)
    with tempfile.TemporaryDirectory() as profile:
        browser = subprocess.Popen(
            ['chromium', '--headless', '--no-sandbox', '--disable-gpu', '--no-first-run',
             '--user-data-dir=' + profile, url],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            finished = done.wait(timeout=600)
        finally:
            browser.terminate()
            try:
                browser.wait(timeout=10)
            except subprocess.TimeoutExpired:
                browser.kill()
                browser.wait()
    server.shutdown()
    if not finished:
        print('no result from the page within 600 s', file=sys.stderr)
        return 1
    value = result['value']
    print(json.dumps(value, indent=1))
    runs = value.get('runs') or []
    if value.get('error') or not runs or any(r.get('error') for r in runs):
        return 1
    best = min(runs, key=lambda r: r['totalMs'])
    print(json.dumps({'atoms': best['atoms'], 'bonds': best['bonds'],
                      'best_read_ms': round(best['readMs'], 1),
                      'best_perceive_ms': round(best['perceiveMs'], 1),
                      'best_total_ms': round(best['totalMs'], 1),
                      'wasm_memory_MB': round(runs[-1]['wasmMemoryMB'])}))
    return 0


if __name__ == '__main__':
    sys.exit(main())
