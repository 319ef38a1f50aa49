#!/usr/bin/env python3
"""Hostile and careless clients against heave, on 127.0.0.1 only, every step bounded in time.

  hostile.py --heave BUILD/server/heave      starts its own `heave serve` instances (free ports) and
                                             checks every item of "What must hold" (issue 12)
  hostile.py --url http://127.0.0.1:PORT     the items that apply through a proxy (nginx), against
             [--slow-deadline S]             whatever listens there; S: the proxy's header timeout

Each check prints one line (ok/FAIL, what it measured); the exit status is the number of failures.
Python 3 standard library only (Debian's python3).
"""
import argparse
import json
import os
import re
import resource
import select
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

FAILURES = []
PLAN = {"vehicle": {"preset": "remus-like"}, "thrust": {"min_n": -30, "max_n": 30}, "target_depth_m": 2, "samples": 20}


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        FAILURES.append(what)


# ---------------------------------------------------------------------------------------------
# Raw HTTP/1.1 on sockets.
def connect(port, timeout=5.0):
    s = socket.create_connection(("127.0.0.1", port), timeout=timeout)
    s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    return s


def readable(socks, timeout):
    """The sockets of `socks` with bytes (or an end) to read within `timeout` s; poll, not select:
    descriptors beyond 1024 are the point of some checks."""
    p = select.poll()
    by_fd = {s.fileno(): s for s in socks}
    for fd in by_fd:
        p.register(fd, select.POLLIN)
    return [by_fd[fd] for fd, _ in p.poll(max(0, int(timeout * 1000)))]


def recv_until_closed(s, timeout):
    """Every byte until the peer closes or `timeout` s pass; (bytes, closed)."""
    data = b""
    end = time.monotonic() + timeout
    while True:
        left = end - time.monotonic()
        if left <= 0:
            return data, False
        if not readable([s], left):
            return data, False
        try:
            chunk = s.recv(65536)
        except (ConnectionResetError, BrokenPipeError):
            return data, True
        if not chunk:
            return data, True
        data += chunk


class Response:
    def __init__(self, status, headers, body):
        self.status, self.headers, self.body = status, headers, body

    def header(self, name):
        return self.headers.get(name.lower(), "")


def parse_responses(data):
    """The whole responses in `data` (Content-Length framed, as heave and nginx answer)."""
    out = []
    while True:
        end = data.find(b"\r\n\r\n")
        if end < 0:
            return out
        lines = data[:end].decode("latin-1").split("\r\n")
        m = re.match(r"HTTP/1\.[01] (\d{3})", lines[0])
        if not m:
            return out
        headers = {}
        for line in lines[1:]:
            k, _, v = line.partition(":")
            headers[k.strip().lower()] = v.strip()
        status = int(m.group(1))
        if status == 100:
            data = data[end + 4:]
            continue
        length = int(headers.get("content-length", "0"))
        if len(data) < end + 4 + length:
            return out
        out.append(Response(status, headers, data[end + 4:end + 4 + length]))
        data = data[end + 4 + length:]


def exchange(port, raw, timeout=5.0):
    """Sends `raw`, reads until closed; (responses, closed, seconds)."""
    t0 = time.monotonic()
    s = connect(port)
    try:
        try:
            s.sendall(raw)
        except (BrokenPipeError, ConnectionResetError):
            pass
        data, closed = recv_until_closed(s, timeout)
    finally:
        s.close()
    return parse_responses(data), closed, time.monotonic() - t0


def request(port, method, path, body=None, headers=None, timeout=5.0):
    h = {"Host": "127.0.0.1", "Connection": "close"}
    h.update(headers or {})
    payload = b""
    if body is not None:
        payload = body if isinstance(body, bytes) else json.dumps(body).encode()
        h.setdefault("Content-Type", "application/json")
        h["Content-Length"] = str(len(payload))
    raw = f"{method} {path} HTTP/1.1\r\n".encode() + "".join(f"{k}: {v}\r\n" for k, v in h.items()).encode() + b"\r\n" + payload
    responses, _, seconds = exchange(port, raw, timeout)
    return (responses[0] if responses else None), seconds


def timed_get(port, path="/healthz", timeout=10.0):
    """(status or None, seconds) of one GET on a fresh connection."""
    try:
        r, seconds = request(port, "GET", path, timeout=timeout)
        return (r.status if r else None), seconds
    except OSError:
        return None, timeout


def rss_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


# ---------------------------------------------------------------------------------------------
# heave serve, started here.
class Heave:
    def __init__(self, binary, *args):
        self.log = tempfile.TemporaryFile()
        self.proc = subprocess.Popen([binary, "serve", "--host", "127.0.0.1", "--port", "0", "--log-level", "warn", *args],
                                     stderr=self.log, stdout=subprocess.DEVNULL)
        self.port = None
        # --log-level warn: no access lines; the startup line is info, so the port comes from /proc.
        end = time.monotonic() + 20
        while time.monotonic() < end and self.port is None:
            self.port = self._listening_port()
            time.sleep(0.05)
        if self.port is None:
            self.stop()
            raise RuntimeError("heave serve did not listen")
        while time.monotonic() < end and timed_get(self.port, timeout=2)[0] != 200:
            time.sleep(0.05)

    def _listening_port(self):
        inodes = set()
        try:
            for fd in os.listdir(f"/proc/{self.proc.pid}/fd"):
                target = os.readlink(f"/proc/{self.proc.pid}/fd/{fd}")
                if target.startswith("socket:["):
                    inodes.add(target[8:-1])
        except OSError:
            return None
        with open("/proc/net/tcp") as f:
            for line in f.readlines()[1:]:
                parts = line.split()
                if parts[3] == "0A" and parts[9] in inodes:  # LISTEN
                    return int(parts[1].split(":")[1], 16)
        return None

    @property
    def pid(self):
        return self.proc.pid

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(20)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


# ---------------------------------------------------------------------------------------------
# The checks. Each takes the port of what it attacks.
def slow_clients(port, count, deadline_s, label):
    """`count` connections send a header byte every 0.5 s; a fresh client meanwhile, each slow one
    cut at the deadline, a fresh client again once they have stopped."""
    slow = []
    for _ in range(count):
        s = connect(port)
        s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Slow: ")
        slow.append(s)
    stop = threading.Event()

    def trickle():
        while not stop.is_set():
            for s in slow:
                try:
                    s.send(b"a")
                except OSError:
                    pass
            stop.wait(0.5)

    t = threading.Thread(target=trickle, daemon=True)
    t0 = time.monotonic()
    t.start()
    time.sleep(0.6)
    status, seconds = timed_get(port)
    check(status == 200 and seconds < min(2.0, deadline_s),
          f"{label}: GET /healthz answered {status} in {seconds:.3f} s while {count} slow clients send a header byte every 0.5 s")
    cut_at = []
    for s in slow:
        data, closed = recv_until_closed(s, max(0.5, deadline_s + 3 - (time.monotonic() - t0)))
        cut_at.append((time.monotonic() - t0) if closed else None)
        s.close()
    stop.set()
    t.join()
    closed = [c for c in cut_at if c is not None]
    check(len(closed) == count and max(closed) <= deadline_s + 2.0,
          f"{label}: all {count} slow clients cut by {max(closed) if closed else float('nan'):.1f} s (deadline {deadline_s} s); {len(closed)} closed")
    status, seconds = timed_get(port)
    check(status == 200 and seconds < 0.5, f"{label}: after the slow clients, GET /healthz {status} in {seconds:.3f} s")


def header_flood(port, label, pid=None, parallel=16, megabytes=20, statuses=(431,)):
    """Requests with `megabytes` MB of short header lines each, `parallel` at once: refused with 431
    (a proxy: 400 or 431) and the connection closed; with `pid`, resident memory stays bounded."""
    line = b"X-Flood: a\r\n"
    block = line * (65536 // len(line))
    before = rss_kib(pid) if pid else 0
    peak = [before]
    results = []

    def flood():
        s = connect(port, timeout=10)
        sent = 0
        try:
            s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n")
            while sent < megabytes * 1_000_000:
                s.sendall(block)
                sent += len(block)
        except OSError:
            pass
        data, _ = recv_until_closed(s, 10)
        s.close()
        rs = parse_responses(data)
        results.append((rs[0].status if rs else None, sent))

    def watch(done):
        while not done.is_set():
            peak[0] = max(peak[0], rss_kib(pid))
            done.wait(0.02)

    done = threading.Event()
    watcher = threading.Thread(target=watch, args=(done,), daemon=True)
    if pid:
        watcher.start()
    threads = [threading.Thread(target=flood) for _ in range(parallel)]
    t0 = time.monotonic()
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    done.set()
    seconds = time.monotonic() - t0
    got = sorted(set(str(s) for s, _ in results))
    check(len(results) == parallel and all(s in statuses for s, _ in results),
          f"{label}: {parallel} x {megabytes} MB of header lines at once: answered {', '.join(got)} in {seconds:.1f} s, "
          f"at most {max(n for _, n in results) / 1e6 if results else 0:.2f} MB sent before the server closed")
    if pid:
        growth_mib = (peak[0] - before) / 1024
        check(growth_mib < 64, f"{label}: resident memory {before / 1024:.0f} MiB before, peak {peak[0] / 1024:.0f} MiB "
                               f"(+{growth_mib:.0f} MiB; bound 64 MiB) during the flood")
    status, seconds = timed_get(port)
    check(status == 200, f"{label}: GET /healthz after the flood: {status} in {seconds:.3f} s")


SMUGGLED = b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n"
FRAMING = [
    ("duplicate Content-Length (different)", b"Content-Length: 2\r\nContent-Length: 40\r\n\r\n{}", (400,)),
    ("duplicate Content-Length (same)", b"Content-Length: 2\r\nContent-Length: 2\r\n\r\n{}", (400,)),
    ("Content-Length and chunked", b"Content-Length: 40\r\nTransfer-Encoding: chunked\r\n\r\n0\r\n\r\n", (400,)),
    ("whitespace before the colon", b"Transfer-Encoding : chunked\r\nContent-Length: 2\r\n\r\n{}", (400,)),
    ("unknown transfer coding", b"Transfer-Encoding: gzip, chunked\r\n\r\n0\r\n\r\n", (400, 501)),
    ("chunked not last", b"Transfer-Encoding: chunked, gzip\r\n\r\n", (400, 501)),
    ("malformed chunk size", b"Transfer-Encoding: chunked\r\n\r\n2\r\n{}\r\nzz\r\n\r\n", (400,)),
    ("Content-Length not a number", b"Content-Length: 2x\r\n\r\n{}", (400,)),
]


def framing(port, label):
    head = b"POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
    for name, rest, allowed in FRAMING:
        # (closed within 4 s: a proxy may linger, reading what the client still sends, before it closes)
        responses, closed, seconds = exchange(port, head + rest + SMUGGLED, timeout=6)
        statuses = [r.status for r in responses]
        check(len(responses) == 1 and statuses[0] in allowed and closed and seconds < 4,
              f"{label}: {name}: answered {statuses}, closed {closed} in {seconds:.2f} s (one answer, {'/'.join(map(str, allowed))}, "
              f"no answer to the bytes after it)")


def pipelining(port, label):
    three = b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\nGET /readyz HTTP/1.1\r\nHost: x\r\n\r\nGET /api/v1/nothing HTTP/1.1\r\nHost: x\r\n\r\n"
    s = connect(port)
    s.sendall(three)
    data = b""
    end = time.monotonic() + 5
    while len(parse_responses(data)) < 3 and time.monotonic() < end:
        if readable([s], 0.2):
            chunk = s.recv(65536)
            if not chunk:
                break
            data += chunk
    s.close()
    rs = parse_responses(data)
    order = [r.status for r in rs]
    check(order == [200, 200, 404] and b'"ok"' in rs[0].body and b'"ready"' in rs[1].body,
          f"{label}: three GETs in one write: {order}, in order")
    body = json.dumps(PLAN).encode()
    many = SMUGGLED * 100 + (b"POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: "
                             + str(len(body)).encode() + b"\r\nConnection: close\r\n\r\n" + body)
    responses, closed, seconds = exchange(port, many, timeout=10)
    statuses = [r.status for r in responses]
    check(len(statuses) == 101 and all(s == 200 for s in statuses) and closed,
          f"{label}: 100 GETs and a POST in one write: {len(statuses)} answers, all 200: {all(s == 200 for s in statuses)}, "
          f"closed after the last in {seconds:.2f} s")


def numbers(port, label):
    problems = []
    body = json.dumps(PLAN).replace('"target_depth_m": 2', '"target_depth_m": 1e999').encode()
    r, _ = request(port, "POST", "/api/v1/plan", body)
    p = json.loads(r.body) if r else {}
    check(r is not None and r.status == 422 and [e["field"] for e in p.get("errors", [])] == ["/target_depth_m"],
          f"{label}: target_depth_m 1e999: {r.status if r else None} at {[e['field'] for e in p.get('errors', [])]}")
    problems.append(r.body if r else b"")
    body = json.dumps(PLAN).replace('"samples": 20', '"samples": 3.0').encode()
    r, _ = request(port, "POST", "/api/v1/plan", body)
    check(r is not None and r.status == 200 and json.loads(r.body)["samples"]["count"] == 3,
          f"{label}: samples 3.0: {r.status if r else None}")
    for bad in (b"{", b'{"target_depth_m": tru}', b"[1,2", b'{"a": 1e999 1}'):
        r, _ = request(port, "POST", "/api/v1/plan", bad)
        problems.append(r.body if r else b"")
    leaked = [b for b in problems if b"json.exception" in b or b"parse_error." in b]
    check(not leaked, f"{label}: no problem document quotes the JSON library's error codes ({len(problems)} checked)")


def static_files(port, label, escape_path):
    r, _ = request(port, "GET", escape_path)
    check(r is not None and r.status == 404 and b"not for clients" not in r.body,
          f"{label}: a symbolic link out of the web root ({escape_path}): {r.status if r else None}")
    for path in ("/index.html%00.js", "/index.html%00", "/%01", "/index.html%0d%0aX:%20y"):
        r, _ = request(port, "GET", path)
        check(r is not None and r.status in (400, 404), f"{label}: GET {path}: {r.status if r else None}")


def many_connections(port, label, counts=(256, 1024)):
    """`n` keep-alive connections, each with one request answered and then idle; a fresh client
    within 2 s; then all `n` send a request at once: each is answered within 2 s (200) or refused at
    once with 503 and Retry-After."""
    for n in counts:
        conns = []
        for _ in range(n):
            try:
                conns.append(connect(port, timeout=10))
            except OSError:
                break
        check(len(conns) == n, f"{label}: {len(conns)} of {n} connections opened")
        status, seconds = timed_get(port)
        check(status == 200 and seconds < 2.0, f"{label}: {n} connections open and idle: a fresh GET /healthz {status} in {seconds:.3f} s")
        t0 = time.monotonic()
        for s in conns:
            try:
                s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
            except OSError:
                pass
        pending = {s: b"" for s in conns}
        latency = {}
        statuses = {}
        end = time.monotonic() + 10
        while pending and time.monotonic() < end:
            for s in readable(list(pending), 0.2):
                try:
                    chunk = s.recv(65536)
                except OSError:
                    chunk = b""
                pending[s] += chunk
                rs = parse_responses(pending[s])
                if rs or not chunk:
                    latency[s] = time.monotonic() - t0
                    statuses[s] = rs[0] if rs else None
                    del pending[s]
        answered = [r for r in statuses.values() if r is not None]
        ok = [r for r in answered if r.status == 200]
        busy = [r for r in answered if r.status == 503 and r.header("Retry-After")]
        slowest = max(latency.values()) if latency else float("nan")
        check(not pending and len(ok) + len(busy) == len(conns) and slowest < 2.0,
              f"{label}: {len(conns)} requests at once on open connections: {len(ok)} answered 200, {len(busy)} refused 503 with "
              f"Retry-After, {len(pending)} unanswered, {len(conns) - len(answered) - len(pending)} closed without answer; slowest {slowest:.3f} s")
        for s in conns:
            s.close()
        time.sleep(0.3)


def busy_workers(port, label):
    """Every worker busy with a long Monte-Carlo: a fresh client gets an answer (or 503 with
    Retry-After) within 2 s."""
    heavy = {"vehicle": {"preset": "remus-like"}, "thrust": {"min_n": -20, "max_n": 20}, "actuator": {"min_n": -40, "max_n": 40},
             "target_depth_m": 20, "series_points": 0, "sensor": {"noise_m": 0.001}, "estimator": {"bandwidth_rad_s": 8.0},
             "disturbance": {"random": {"rms_n": 0.3}}, "monte_carlo": {"runs": 140, "band_points": 0}}
    results = []

    def run():
        r, seconds = request(port, "POST", "/api/v1/montecarlo", heavy, timeout=60)
        results.append((r.status if r else None, seconds))

    t = threading.Thread(target=run)
    t.start()
    time.sleep(0.3)
    r, seconds = request(port, "GET", "/healthz", timeout=10)
    t.join(60)
    if results and results[0][0] != 200:
        print(f"     (the Monte-Carlo request was answered {results[0][0]})")
    status = r.status if r else None
    check(status in (200, 503) and seconds < 2.0 and (status != 503 or r.header("Retry-After")),
          f"{label}: GET /healthz while the only worker runs a Monte-Carlo ({results[0][1] if results else float('nan'):.1f} s, "
          f"{results[0][0] if results else None}): {status} in {seconds:.3f} s")


def sigterm_with_slow_client(binary, label):
    h = Heave(binary, "--request-timeout", "2", "--drain-delay", "1")
    s = connect(h.port)
    s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Slow: ")
    stop = threading.Event()

    def trickle():
        while not stop.is_set():
            try:
                s.send(b"a")
            except OSError:
                return
            stop.wait(0.3)

    t = threading.Thread(target=trickle, daemon=True)
    t.start()
    time.sleep(0.5)
    t0 = time.monotonic()
    h.proc.send_signal(signal.SIGTERM)
    try:
        code = h.proc.wait(15)
    except subprocess.TimeoutExpired:
        code = None
    seconds = time.monotonic() - t0
    stop.set()
    s.close()
    h.stop()
    check(code == 0 and seconds <= 1 + 2 + 1.0,
          f"{label}: SIGTERM with a slow client open: exit {code} in {seconds:.2f} s (drain delay 1 s + request timeout 2 s)")


def sigterm_under_load(binary, label, clients=16):
    """Keep-alive clients loop requests while SIGTERM arrives (drain delay 1 s): no request written
    on an open connection goes unanswered, and every answer after SIGTERM says Connection: close."""
    h = Heave(binary, "--drain-delay", "1", "--threads", "8")
    body = json.dumps(PLAN).encode()
    plan = (b"POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: "
            + str(len(body)).encode() + b"\r\n\r\n" + body)
    get = b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n"
    # lost: requests on a connection that had answered before (kept alive); reset: the first request
    # of a new connection unanswered (a connection the kernel had queued when the listener closed:
    # heave accepts its whole queue before closing, so none); refused: connect() failed after the close.
    stats = {"answered": 0, "lost": 0, "reset": 0, "after": 0, "after_close": 0, "refused": 0}
    lock = threading.Lock()
    term_at = [None]

    def client(i):
        end = time.monotonic() + 20
        s = None
        n = 0
        while time.monotonic() < end:
            if s is None:
                used = 0
                try:
                    s = connect(h.port, timeout=5)
                except OSError:
                    with lock:
                        stats["refused"] += 1
                    return  # the listener is closed: the client would go elsewhere
            req = plan if n % 2 else get
            n += 1
            sent_at = time.monotonic()
            try:
                s.sendall(req)
            except OSError:
                with lock:
                    stats["lost" if used else "reset"] += 1
                s.close()
                s = None
                continue
            used += 1
            data = b""
            rs = []
            while not rs:
                try:
                    chunk = s.recv(65536)
                except OSError:
                    chunk = b""
                if not chunk:
                    break
                data += chunk
                rs = parse_responses(data)
            with lock:
                if not rs:
                    stats["lost" if used > 1 else "reset"] += 1
                else:
                    stats["answered"] += 1
                    if term_at[0] is not None and sent_at > term_at[0] + 0.05:
                        stats["after"] += 1
                        stats["after_close"] += rs[0].header("Connection").lower() == "close"
            if not rs or rs[0].header("Connection").lower() == "close":
                s.close()
                s = None

    threads = [threading.Thread(target=client, args=(i,)) for i in range(clients)]
    for t in threads:
        t.start()
    time.sleep(1.0)
    term_at[0] = time.monotonic()
    h.proc.send_signal(signal.SIGTERM)
    try:
        code = h.proc.wait(15)
    except subprocess.TimeoutExpired:
        code = None
    for t in threads:
        t.join(30)
    h.stop()
    check(code == 0 and stats["lost"] == 0 and stats["reset"] == 0 and stats["after"] > 0 and stats["after_close"] == stats["after"],
          f"{label}: SIGTERM under {clients} keep-alive clients: exit {code}, {stats['answered']} answered, {stats['lost']} lost on "
          f"kept-alive connections, {stats['reset']} first requests of new connections reset, {stats['refused']} connections refused once the listener closed, "
          f"{stats['after_close']} of {stats['after']} answers after SIGTERM with Connection: close")


# ---------------------------------------------------------------------------------------------
def direct(binary):
    web = tempfile.mkdtemp(prefix="heave-hostile-web-")
    outside = tempfile.mkdtemp(prefix="heave-hostile-outside-")
    try:
        with open(os.path.join(web, "index.html"), "w") as f:
            f.write("<!doctype html><title>heave</title>")
        with open(os.path.join(outside, "secret.txt"), "w") as f:
            f.write("not for clients")
        os.symlink(os.path.join(outside, "secret.txt"), os.path.join(web, "secret.txt"))
        h = Heave(binary, "--threads", "4", "--request-timeout", "3", "--web-root", web)
        try:
            label = "heave --threads 4 --request-timeout 3"
            slow_clients(h.port, 64, 3, label)
            framing(h.port, label)
            pipelining(h.port, label)
            numbers(h.port, label)
            static_files(h.port, label, "/secret.txt")
            header_flood(h.port, label, pid=h.pid)
            many_connections(h.port, label)
            check(h.proc.poll() is None, f"{label}: still running, resident memory {rss_kib(h.pid) / 1024:.0f} MiB")
        finally:
            h.stop()
        h = Heave(binary, "--threads", "1")
        try:
            busy_workers(h.port, "heave --threads 1")
        finally:
            h.stop()
        h = Heave(binary, "--max-connections", "32")
        try:
            conns = [connect(h.port) for _ in range(32)]
            time.sleep(0.2)
            r, seconds = request(h.port, "GET", "/healthz")
            check(r is not None and r.status == 503 and r.header("Retry-After") == "1" and seconds < 1.0,
                  f"heave --max-connections 32: the 33rd connection: {r.status if r else None} Retry-After {r.header('Retry-After') if r else ''} in {seconds:.3f} s")
            for s in conns:
                s.close()
        finally:
            h.stop()
        sigterm_with_slow_client(binary, "heave --drain-delay 1 --request-timeout 2")
        sigterm_under_load(binary, "heave --drain-delay 1 --threads 8")
    finally:
        shutil.rmtree(web)
        shutil.rmtree(outside)


def through_proxy(url, deadline):
    port = int(url.rstrip("/").rsplit(":", 1)[1])
    label = f"nginx {url}"
    slow_clients(port, 64, deadline, label)
    framing(port, label)
    pipelining(port, label)
    numbers(port, label)
    header_flood(port, label, statuses=(400, 431, 494))
    many_connections(port, label)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--heave")
    ap.add_argument("--url")
    ap.add_argument("--slow-deadline", type=float, default=10)
    a = ap.parse_args()
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    resource.setrlimit(resource.RLIMIT_NOFILE, (hard, hard))
    t0 = time.monotonic()
    if a.heave:
        direct(a.heave)
    if a.url:
        through_proxy(a.url, a.slow_deadline)
    print(f"hostile: {len(FAILURES)} failed, in {time.monotonic() - t0:.0f} s", flush=True)
    sys.exit(min(len(FAILURES), 100))


if __name__ == "__main__":
    main()
