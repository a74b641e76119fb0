#!/usr/bin/env bash
# rad nlu serve over loopback: Rasa's endpoints answer as Rasa's do; hostile requests (a huge
# body, a truncated one, bytes that are not UTF-8, malformed JSON, a garbage request line, a
# client that stalls mid-request) get 4xx or are dropped and the server keeps serving; 8
# concurrent clients all get answers (requests per second and p99 latency printed); SIGTERM stops
# it with exit 0; a port in use is exit 2 with a message. Bounded: every wait has a limit.
# usage: nlu_serve.sh RAD SCRATCH_DIR
set -euo pipefail
# shellcheck source=cli_lib.sh
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$@"

timeout 300 "$rad" nlu serve --port 0 --timeout 1 >serve.out 2>serve.err &
server=$!
trap 'kill -KILL $server 2>/dev/null || true' EXIT
port=
for _ in $(seq 1 300); do  # training the model takes a few seconds
  port=$(grep -o 'listening on http://127.0.0.1:[0-9]*' serve.out | grep -o '[0-9]*$' || true)
  [ -n "$port" ] && break
  kill -0 $server 2>/dev/null || { cat serve.out serve.err; fail "the server exited at start"; }
  sleep 0.1
done
[ -n "$port" ] || { cat serve.out serve.err; fail "the server did not listen within 30 s"; }

python3 - "$port" <<'PY' || fail "the client checks"
import http.client, json, socket, sys, threading, time
port = int(sys.argv[1])

def call(method, path, body=None):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    c.request(method, path, body=body, headers={"Content-Type": "application/json"})
    r = c.getresponse()
    data = r.read()
    c.close()
    return r.status, data

def raw(data, wait=5.0):
    """Sends bytes on a fresh connection; returns what came back before the server closed it."""
    s = socket.create_connection(("127.0.0.1", port), timeout=wait)
    try:
        s.sendall(data)
        s.shutdown(socket.SHUT_WR)
    except OSError:
        pass
    got = b""
    try:
        while True:
            chunk = s.recv(65536)
            if not chunk:
                break
            got += chunk
    except (socket.timeout, ConnectionResetError):
        pass
    s.close()
    return got

status, body = call("GET", "/status")
assert status == 200 and len(json.loads(body)["model_id"]) == 16, body
status, body = call("POST", "/model/parse", json.dumps({"text": "stop, that hurts"}))
assert status == 200, body
parsed = json.loads(body)
assert parsed["text"] == "stop, that hurts" and parsed["intent"]["name"], body
status, body = call("POST", "/webhooks/rest/webhook", json.dumps({"sender": "t", "message": "pause please"}))
assert status == 200, body
replies = json.loads(body)
assert replies and replies[0]["recipient_id"] == "t" and replies[0]["text"], body
assert any(m.get("custom", {}).get("request") == "pause" for m in replies), body

# Hostile requests: each gets its 4xx (or the connection is dropped), and the server goes on.
for path, payload, want in [
    ("/model/parse", b"x" * (1 << 20), 413),               # over the 64 KiB limit
    ("/model/parse", b'{"text": "\xff\xfe"}', 400),         # not UTF-8
    ("/model/parse", b'{"text": ', 400),                    # malformed JSON
    ("/model/parse", b'{"txt": "hi"}', 400),                # wrong field
    ("/webhooks/rest/webhook", b'"just a string"', 400),    # not an object
    ("/model/train", b"{}", 404),                           # not an endpoint here
]:
    status, body = call("POST", path, payload)
    assert status == want, (path, payload[:40], status, body[:200])
    assert json.loads(body)["status"] == "failure", body
# Truncated: the body announced is never sent in full.
raw(b"POST /model/parse HTTP/1.1\r\nHost: x\r\nContent-Length: 100\r\n\r\n{\"text\":")
# A garbage request line and a 100 kB header: a 4xx, or dropped.
for junk in [b"\x00\xff\xfe GARBAGE\r\n\r\n", b"GET / HTTP/1.1\r\nX: " + b"a" * 100000 + b"\r\n\r\n"]:
    got = raw(junk)
    assert got == b"" or got.startswith(b"HTTP/1.1 4"), got[:100]
# A client that stalls mid-request is dropped after the 1 s read timeout.
s = socket.create_connection(("127.0.0.1", port), timeout=10)
s.sendall(b"POST /model/parse HTTP/1.1\r\nHost: x\r\n")
t0 = time.monotonic()
try:
    while s.recv(4096):
        pass
except (socket.timeout, ConnectionResetError):
    pass
stalled = time.monotonic() - t0
s.close()
assert stalled < 8.0, f"a stalled client held its connection {stalled:.1f} s"
assert call("GET", "/status")[0] == 200

# 8 concurrent clients, 50 requests each on a kept-alive connection.
latencies, errors = [], []
lock = threading.Lock()
def client(k):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    for i in range(50):
        body = json.dumps({"text": f"could you go a little slower {k} {i}"})
        t = time.perf_counter()
        c.request("POST", "/model/parse", body=body)
        r = c.getresponse()
        r.read()
        dt = time.perf_counter() - t
        with lock:
            latencies.append(dt)
            if r.status != 200:
                errors.append(r.status)
    c.close()
t0 = time.perf_counter()
threads = [threading.Thread(target=client, args=(k,)) for k in range(8)]
for t in threads: t.start()
for t in threads: t.join()
wall = time.perf_counter() - t0
assert not errors and len(latencies) == 400, (errors[:5], len(latencies))
latencies.sort()
print(f"8 clients x 50 requests: {400 / wall:.0f} requests/s, p99 {1000 * latencies[int(0.99 * 399)]:.1f} ms"
      " (not checked: the machine is shared)")
PY

# A second server on the port in use: exit 2 and say so (it must not share the port).
[ "$(exit_code timeout 60 "$rad" nlu serve --port "$port")" = 2 ] || fail "a busy port: $(cat out.txt err.txt)"
grep -q "cannot listen on 127.0.0.1:$port" err.txt || fail "no message for a busy port: $(cat err.txt)"

kill -TERM $server
for _ in $(seq 1 50); do kill -0 $server 2>/dev/null || break; sleep 0.1; done
kill -0 $server 2>/dev/null && fail "the server did not stop within 5 s of SIGTERM"
code=0
wait $server || code=$?
[ "$code" = 0 ] || { cat serve.out serve.err; fail "exit $code after SIGTERM"; }
grep -q "rad nlu serve: stopped" serve.out || fail "no stop message: $(cat serve.out)"
if grep -qE 'Sanitizer|runtime error:|terminate called' serve.err; then
  cat serve.err
  fail "the server reported a sanitizer error"
fi

echo "nlu serve: endpoints, hostile requests, 8 concurrent clients and shutdown checked"
