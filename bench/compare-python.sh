#!/usr/bin/env bash
# The Python module against the CLI and numpy, in one run (docs/performance.md): importing it, a
# 256^3 float32 array to a volume and back against numpy's own copy, and Figure 2 rendered by
# `volt render` and by volt.render, best of five each.
#   bash bench/compare-python.sh [BUILD]      (after make demo, which builds samples/*.vdb)
set -euo pipefail
build=${1:-build}
export PYTHONPATH=$build/python
py=/usr/bin/python3
best() { sort -n | head -1; }
for i in 1 2 3 4 5; do
    s=$EPOCHREALTIME; $py -c "import volt"; e=$EPOCHREALTIME; echo "$e - $s" | bc
done | best | sed 's/^/python3 -c "import volt" (s): /'
for i in 1 2 3 4 5; do
    s=$EPOCHREALTIME; $py -c "pass"; e=$EPOCHREALTIME; echo "$e - $s" | bc
done | best | sed 's/^/python3 -c pass (s): /'
$py - <<'PY'
import time, numpy as np, volt
a = np.random.default_rng(1).random((256, 256, 256), dtype=np.float32)
def best(f, n=5):
    t = []
    for _ in range(n):
        s = time.perf_counter(); f(); t.append(time.perf_counter() - s)
    return min(t)
print("256^3 from_numpy + to_numpy (s):", round(best(lambda: volt.Volume.from_numpy(a).to_numpy()), 3))
print("256^3 numpy copy (s):", round(best(lambda: a.copy()), 3))
PY
for i in 1 2 3 4 5; do
    s=$EPOCHREALTIME; "$build/bin/volt" render samples/figure2/scene.toml -o /tmp/volt-bench-cli.png >/dev/null; e=$EPOCHREALTIME
    echo "$e - $s" | bc
done | best | sed 's/^/volt render figure2 (s): /'
for i in 1 2 3 4 5; do
    s=$EPOCHREALTIME
    $py -c "import volt; volt.render(volt.Scene('samples/figure2/scene.toml'))._repr_png_()"
    e=$EPOCHREALTIME; echo "$e - $s" | bc
done | best | sed 's/^/python3: volt.render figure2, with start-up and PNG (s): /'
