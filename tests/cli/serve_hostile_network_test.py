#!/usr/bin/env python3
"""ctest jcfc_serve_hostile_network: `jcfc serve` against clients that flood, trickle and lie.

  serve_hostile_network_test.py JCFC REPO_ROOT

- A header flood (2,000,000 header lines on one connection, three times) is cut off after the
  16 KiB head limit with 431, and the server's resident size stays flat (it grew 48 -> 571 MB
  and then aborted with std::bad_alloc when cpp-httplib stored every line).
- Slowloris: 8 connections from one address sending a header byte a second. At most 6 are
  admitted (the rest get 503 at once), each is closed by the 5 s head deadline, and a normal
  request from another address is answered meanwhile (it waited 60 s when 8 slow clients held
  all 8 workers).
- A second Host header is refused (400); 65 headers are refused (431).
Clients bind 127.0.0.2 and 127.0.0.3 as their source addresses: all of 127/8 is loopback.
"""
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time

jcfc, root = sys.argv[1], sys.argv[2]
failures = 0


def check(name, ok, detail=""):
    global failures
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else ": " + detail), flush=True)
    failures += 0 if ok else 1


def connect(port, source="127.0.0.1", timeout=10):
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.settimeout(timeout)
    s.bind((source, 0))
    s.connect(("127.0.0.1", port))
    return s


def status_of(reply):
    m = re.match(rb"HTTP/1\.1 (\d{3})", reply)
    return int(m.group(1)) if m else None


def read_reply(s):
    data = b""
    try:
        while True:
            chunk = s.recv(65536)
            if not chunk:
                break
            data += chunk
    except (socket.timeout, ConnectionResetError):
        pass
    return data


def request(port, head, source="127.0.0.1"):
    s = connect(port, source)
    try:
        s.sendall(head)
        return read_reply(s)
    finally:
        s.close()


def rss_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


def flood(port, lines):
    """Sends a request line, a Host and `lines` header lines as fast as the server takes them."""
    s = connect(port)
    sent = 0
    reply = b""
    try:
        s.sendall(b"GET / HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n" % port)
        batch = b"".join(b"X-Flood-%07d: v\r\n" % i for i in range(10000))
        while sent < lines:
            s.sendall(batch)
            sent += 10000
    except (BrokenPipeError, ConnectionResetError, socket.timeout):
        pass
    reply = read_reply(s)
    s.close()
    return sent, reply


def slow_client(port, source, results, index):
    """Sends a partial head, then one header byte a second until the server closes."""
    start = time.monotonic()
    try:
        s = connect(port, source, timeout=30)
        s.sendall(b"GET / HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nX-Slow: " % port)
        reply = b""
        s.settimeout(1.0)
        while time.monotonic() - start < 30:
            try:
                chunk = s.recv(4096)
                if not chunk:
                    break
                reply += chunk
            except socket.timeout:
                try:
                    s.sendall(b"a")
                except (BrokenPipeError, ConnectionResetError):
                    break
            except ConnectionResetError:
                break
        s.close()
        results[index] = (status_of(reply), time.monotonic() - start)
    except OSError as e:
        results[index] = ("error " + str(e), time.monotonic() - start)


work = tempfile.mkdtemp()
server = None
try:
    os.makedirs(f"{work}/web")
    for f in ["serve.html", "app.js", "serve.js", "jcf_web.js", "jcf_web.wasm"]:
        with open(f"{work}/web/{f}", "w") as out:
            out.write(f"asset {f}\n")
    shutil.copy(f"{root}/configs/education.json", f"{work}/edu.json")
    server = subprocess.Popen(
        [jcfc, "serve", f"{work}/edu.json", "--port", "0", "--web-root", f"{work}/web",
         "--cache-dir", f"{work}/cache"],
        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    port = None
    for line in server.stdout:
        m = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        if m:
            port = int(m.group(1))
            break
    if port is None:
        print("FAIL jcfc serve did not start")
        sys.exit(1)
    threading.Thread(target=lambda: server.stdout.read(), daemon=True).start()
    good = b"GET /app.js HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n\r\n" % port
    check("serves a plain request", status_of(request(port, good)) == 200)

    before = rss_kib(server.pid)
    floods = []
    for _ in range(3):
        sent, reply = flood(port, 2_000_000)
        floods.append((sent, status_of(reply)))
    after = rss_kib(server.pid)
    # The 431 may be lost to the reset that closing on a still-sending client causes; what
    # matters is that the server stopped reading long before the flood ended.
    check(f"header floods are cut off, 431 where the reply arrives ({floods})",
          all(sent < 2_000_000 and status in (431, None) for sent, status in floods))
    check(f"resident size flat under the floods ({before} -> {after} KiB)",
          after - before < 8 * 1024, f"grew by {after - before} KiB")
    check("still serving after the floods", status_of(request(port, good)) == 200)

    results = [None] * 8
    slow = [threading.Thread(target=slow_client, args=(port, "127.0.0.2", results, i))
            for i in range(8)]
    for t in slow:
        t.start()
    time.sleep(1.5)  # all eight connected and trickling
    start = time.monotonic()
    reply = request(port, good, source="127.0.0.3")
    waited = time.monotonic() - start
    check(f"a normal request is answered beside 8 slow clients ({waited:.2f} s)",
          status_of(reply) == 200 and waited < 3, f"status {status_of(reply)}")
    for t in slow:
        t.join()
    refused = [r for r in results if r and r[0] == 503]
    # Closed at the head deadline: the 408, or a reset when a trickled byte reaches the server
    # after its drain and before its close (the reset can discard the unread 408).
    timed_out = [r for r in results if r and r[0] in (408, None) and r[1] >= 1]
    check(f"at most 6 slow connections from one address admitted ({results})",
          len(refused) == 2 and len(timed_out) == 6)
    check("each admitted slow client is closed by the head deadline",
          all(4 <= r[1] < 12 for r in timed_out), str(timed_out))

    two_hosts = b"GET /app.js HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nHost: evil.example\r\n\r\n" % port
    check("a second Host header is refused (400)", status_of(request(port, two_hosts)) == 400)
    many = (b"GET /app.js HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n" % port +
            b"".join(b"X-H%d: v\r\n" % i for i in range(64)) + b"\r\n")
    check("65 headers are refused (431)", status_of(request(port, many)) == 431)
    check("still serving at the end", status_of(request(port, good)) == 200)
finally:
    if server:
        server.terminate()
        server.wait(timeout=30)
    shutil.rmtree(work, ignore_errors=True)
sys.exit(1 if failures else 0)
