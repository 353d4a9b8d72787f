#!/usr/bin/env python3
"""`rampart view`: bad input gives one clear error and exit 2 with nothing written; the server answers
GET/HEAD for files under DIR only, on 127.0.0.1, and stops on Ctrl-C (SIGINT) with exit 0.

    view_cli_test.py RAMPART_BIN SOURCE_DIR WORK_DIR

Standard library only. Prints "N passed, M failed".
"""
import http.client
import json
import os
import re
import shutil
import signal
import subprocess
import sys

rampart, source, work = sys.argv[1], sys.argv[2], sys.argv[3]
fixture = os.path.join(source, "web", "fixtures", "experiment2-handmade.json")
passed = failed = 0


def check(cond, what, detail=""):
    global passed, failed
    if cond:
        passed += 1
        print("ok   " + what)
    else:
        failed += 1
        print("FAIL " + what + (": " + detail if detail else ""))


def run(*args, env=None):
    p = subprocess.run([rampart, *args], capture_output=True, text=True, env=env, timeout=60)
    return p.returncode, p.stdout, p.stderr


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)

# a fake built viewer, so these tests do not need npm
assets = os.path.join(work, "assets-built")
os.makedirs(os.path.join(assets, "assets"))
with open(os.path.join(assets, "index.html"), "w") as f:
    f.write("<!doctype html><title>viewer</title>")
with open(os.path.join(assets, "assets", "viewer.js"), "w") as f:
    f.write("console.log('viewer');")
env = dict(os.environ, RAMPART_WEB_DIR=assets)

with open(fixture) as f:
    text = f.read()
truncated = os.path.join(work, "truncated.json")
with open(truncated, "w") as f:
    f.write(text[: len(text) // 2])
v2 = os.path.join(work, "v2.json")
log = json.loads(text)
with open(v2, "w") as f:
    json.dump(dict(log, version=2), f)

# --- bad input ---------------------------------------------------------------------------------
code, out, err = run("view", os.path.join(work, "nowhere"))
check(code == 2 and "no such directory" in err, "a missing directory is exit 2 with its name", err)

out_dir = os.path.join(work, "from-truncated")
code, out, err = run("view", out_dir, "--log", truncated, "--no-serve", env=env)
check(code == 2 and "truncated.json:1:" in err and "not valid JSON (is the file truncated?)" in err,
      "a truncated log is exit 2 naming the file, line and problem", err)
check(not os.path.exists(out_dir), "nothing is written for a truncated log")

out_dir = os.path.join(work, "from-v2")
code, out, err = run("view", out_dir, "--log", v2, "--no-serve", env=env)
check(code == 2 and "mission log version 2 is not supported" in err, "a version-2 log is exit 2", err)
check(not os.path.exists(out_dir), "nothing is written for a version-2 log")

out_dir = os.path.join(work, "no-assets")
empty = os.path.join(work, "empty")
os.makedirs(empty)
code, out, err = run("view", out_dir, "--log", fixture, "--no-serve", env=dict(os.environ, RAMPART_WEB_DIR=empty))
check(code == 2 and "the built web viewer is missing" in err and empty in err,
      "missing web assets are exit 2 saying where rampart looked", err)
check(not os.path.exists(out_dir), "nothing is written without web assets")

code, out, err = run("view", work, "--port", "70000")
check(code == 2, "a port out of range is exit 2", err)

code, out, err = run("view", work, "--no-serve")
check(code == 2 and "not a viewer directory" in err, "a directory without index.html is refused", err)

# --- a viewer directory and its server ---------------------------------------------------------
viewer = os.path.join(work, "viewer")
code, out, err = run("view", viewer, "--log", fixture, "--no-serve", env=env)
check(code == 0 and "wrote the viewer" in out, "--log --no-serve writes the directory", err)
for name in ["index.html", "assets/viewer.js", "mission.json", "mission.js"]:
    check(os.path.isfile(os.path.join(viewer, name)), "the viewer directory has " + name)
with open(os.path.join(viewer, "mission.json")) as f:
    check(json.load(f) == log, "mission.json is the log")
with open(os.path.join(viewer, "mission.js")) as f:
    js = f.read()
check(js.startswith("window.RAMPART_MISSION = ") and js.endswith(";\n"), "mission.js sets the global")

server = subprocess.Popen([rampart, "view", viewer, "--port", "0"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True)
line = server.stdout.readline()
m = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
check(m is not None, "the server prints its address", line)
if m:
    port = int(m.group(1))

    def request(method, path):
        c = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
        c.request(method, path)
        r = c.getresponse()
        body = r.read()
        c.close()
        return r.status, r.getheader("Content-Type"), body

    # an idle connection (as browsers open ahead of time) must not hold up other requests
    idle = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    idle.connect()
    status, ctype, body = request("GET", "/")
    check(status == 200 and ctype.startswith("text/html") and b"viewer" in body, "GET / is index.html", str(status))
    status, ctype, body = request("GET", "/mission.json?x=1")
    check(status == 200 and ctype == "application/json" and json.loads(body)["format"] == "rampart-mission",
          "GET /mission.json?x=1 is the log as JSON", str(status))
    status, ctype, body = request("GET", "/assets/viewer.js")
    check(status == 200 and ctype.startswith("text/javascript"), "scripts are served as JavaScript", str(ctype))
    status, ctype, body = request("HEAD", "/mission.js")
    check(status == 200 and body == b"", "HEAD answers without a body", str(status))
    for path in ["/../view_cli_test.py", "/%2e%2e/truncated.json", "/assets/../../truncated.json", "/nope.html"]:
        status, _, _ = request("GET", path)
        check(status == 404, "GET %s is 404 (never outside the directory)" % path, str(status))
    status, _, _ = request("POST", "/")
    check(status == 405, "POST is 405", str(status))
    idle.close()
server.send_signal(signal.SIGINT)
try:
    code = server.wait(timeout=10)
except subprocess.TimeoutExpired:
    server.kill()
    code = "hung"
rest = server.stdout.read()
check(code == 0 and "stopped" in rest, "Ctrl-C stops the server with exit 0", "exit %s" % code)

print("%d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
