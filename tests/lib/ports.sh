# Free ports for the script tests, which run in parallel under ctest: source this file.

# free_tcp_base_in FIRST END N: a base port in [FIRST, END) (the calling test family's range) with BASE + 10*i free
# for i < N (ground-station ports are BASE + 10*(MAV-1)) just now; exit status 1 when none is found
free_tcp_base_in() {
  python3 - "$1" "$2" "$3" <<'PY'
import random, socket, sys
first, end, n = (int(a) for a in sys.argv[1:4])
bases = range(first, end - 10 * n, 10)
for base in random.sample(bases, min(150, len(bases))):
    try:
        held = []
        for i in range(n):
            s = socket.socket(); s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            s.bind(("127.0.0.1", base + 10 * i)); held.append(s)
        print(base); sys.exit(0)
    except OSError:
        pass
sys.exit(1)
PY
}
