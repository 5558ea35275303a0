#!/usr/bin/env bash
# No input from the network makes skyweave write outside its run folder (issue: reliability and security, item 7).
# A paced run of the ground-station scenario is traced with strace while a client sends it garbage, frames of every
# message id, and the commands and messages that make a real autopilot write files (PARAM_SET, PREFLIGHT_STORAGE,
# LOGGING_START, reboot, with path-like texts); every file the process creates, writes, renames or removes must lie in
# the run folder. Exit 77 (skipped) without strace.
# Usage: writes_only_run_folder_test.sh SKYWEAVE_BIN
set -u
bin=$1
command -v strace >/dev/null || { echo "SKIP: strace is not installed"; exit 77; }
tmp=$(mktemp -d)
trap 'kill -9 $run 2>/dev/null; rm -rf "$tmp"' EXIT
# a base port in this test's range 34000-34999 whose ports BASE + 10*i (one per MAV) are free just now: a port derived
# from the pid alone collided with other tests running in parallel
source "$(dirname "$0")/../lib/ports.sh"
port=$(free_tcp_base_in 34000 35000 10) || { echo "FAIL: no free TCP ports in 34000-34999"; exit 1; }
out=$tmp/run
# LeakSanitizer cannot work under ptrace: in the make sanitize build the traced run checks no leaks (every other test
# of that build does)
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" strace -f -qq -o "$tmp/trace" -e trace=open,openat,creat,mkdir,mkdirat,rename,renameat,renameat2,unlink,unlinkat,link,linkat,symlink,symlinkat,truncate \
  "$bin" run "$(dirname "$0")/../../scenarios/gcs.yaml" --speed 5 --set duration_s=20 --gcs-tcp-port "$port" --quiet \
  --out "$out" >"$tmp/run.log" 2>&1 &
run=$!
python3 - "$port" <<'PY'
import random, socket, struct, sys, time
port = int(sys.argv[1])

def crc(data, extra):
    c = 0xFFFF
    for b in bytes(data) + bytes([extra]):
        t = b ^ (c & 0xFF)
        t = (t ^ (t << 4)) & 0xFF
        c = ((c >> 8) ^ (t << 8) ^ (t << 3) ^ (t >> 4)) & 0xFFFF
    return c

seq = 0
def frame(msgid, payload, extra):
    global seq
    seq = (seq + 1) & 0xFF
    head = bytes([len(payload), 0, 0, seq, 255, 190]) + struct.pack('<I', msgid)[:3]
    return b'\xfd' + head + payload + struct.pack('<H', crc(head + payload, extra))

def command_long(cmd, *p):
    p = list(p) + [0.0] * (7 - len(p))
    return frame(76, struct.pack('<7fHBBB', *p, cmd, 1, 1, 0), 152)

def param_set(name, value):
    return frame(23, struct.pack('<fBB16sB', value, 1, 1, name.encode()[:16], 9), 168)

for _ in range(100):
    try:
        s = socket.create_connection(('127.0.0.1', port), timeout=1)
        break
    except OSError:
        time.sleep(0.1)
else:
    sys.exit('no ground-station port')
rng = random.Random(7)
sends = [
    command_long(245, 1, 1, 1, 1),           # MAV_CMD_PREFLIGHT_STORAGE: write parameters, mission, logs
    command_long(2510),                      # MAV_CMD_LOGGING_START
    command_long(246, 1, 1),                 # MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN
    command_long(42600, 1),                  # MAV_CMD_DO_SET_STANDARD_MODE (unknown or not, must not write)
    param_set('../../../../tmp/x', 1.0),
    param_set('SYSID_THISMAV', 7.0),
    param_set('LOG_BACKEND_TYPE', 3.0),
]
for i in range(400):
    s.sendall(rng.choice(sends))
    msgid = rng.randrange(0, 1 << 16)       # any message id, random payload and CRC extra
    s.sendall(frame(msgid, bytes(rng.randrange(256) for _ in range(rng.randrange(1, 60))), rng.randrange(256)))
    if i % 20 == 0:
        s.sendall(bytes(rng.randrange(256) for _ in range(2000)))
        s.sendall(('../' * 50 + 'etc/passwd\0/tmp/skyweave-escape\n').encode())
s.close()
PY
wait $run
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: the run exited $rc: $(cat "$tmp/run.log")"; exit 1; }
real_out=$(realpath "$out")
# paths of calls that create, write, rename or remove (opens for reading only are fine anywhere)
bad=$(python3 - "$tmp/trace" "$real_out" "$PWD" <<'PY'
import os, re, sys
trace, out, cwd = sys.argv[1], sys.argv[2], sys.argv[3]
writing = re.compile(r'O_WRONLY|O_RDWR|O_CREAT|O_TRUNC|O_APPEND')
bad = set()
for line in open(trace):
    m = re.search(r'\b(open|openat|creat|mkdir|mkdirat|rename|renameat2?|unlink|unlinkat|link|linkat|symlink|symlinkat|truncate)\((.*)', line)
    if not m or '= -1' in line:
        continue
    call, args = m.groups()
    if call in ('open', 'openat') and not writing.search(args):
        continue
    for p in re.findall(r'"((?:[^"\\]|\\.)*)"', args):
        path = os.path.normpath(os.path.join(cwd, p))
        if path == out or path.startswith(out + '/') or path.startswith('/dev/') or path.startswith('/proc/'):
            continue
        if call in ('mkdir', 'mkdirat') and out.startswith(path + '/'):
            continue  # a parent of the run folder being made
        bad.add(f'{call} {p}')
print('\n'.join(sorted(bad)))
PY
)
if [ -n "$bad" ]; then
  echo "FAIL: skyweave wrote outside its run folder $real_out:"
  echo "$bad"
  exit 1
fi
writes=$(grep -cE 'O_WRONLY|O_CREAT' "$tmp/trace")
[ "$writes" -ge 5 ] || { echo "FAIL: the trace shows only $writes file writes (the tracing did not work?)"; exit 1; }
echo "PASS: $writes writing opens, all inside the run folder, with hostile bytes and file-writing commands on the port"
