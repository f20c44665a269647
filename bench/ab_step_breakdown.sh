#!/usr/bin/env bash
# Two builds side by side: bench/step_breakdown.py from tree BASE and tree NEW (each with its plugin built), alternately
# first, for each n, R repeats; prints one line per run and the medians of BASE / NEW per n (> 1: NEW is faster).
# Usage: bench/ab_step_breakdown.sh BASE NEW [R=6] [N="16000 1000"] [STEPS=3000] [WARM=3000]
# (a clone of HEAD for BASE: git clone . /tmp/base && make -C /tmp/base plugin; the host's load falls on both alike.
# STEPS=3000 times 0.2 s at n = 1000, where two series' medians came out 1.11 and 1.03: time n = 1000 apart with
# STEPS=30000, e.g. bench/ab_step_breakdown.sh BASE NEW 8 1000 30000 3000)
set -euo pipefail
base=$(realpath "$1"); new=$(realpath "$2"); R=${3:-6}; N=${4:-"16000 1000"}; STEPS=${5:-3000}; WARM=${6:-3000}
for t in "$base" "$new"; do
  [ -f "$t/bench/step_breakdown.py" ] || { echo "$t has no bench/step_breakdown.py: BASE and NEW must be at or after the commit that added it" >&2; exit 2; }
done
out=$(mktemp)
for r in $(seq 1 "$R"); do
  for n in $N; do
    if [ $((r % 2)) = 1 ]; then order="$base $new"; else order="$new $base"; fi
    for t in $order; do
      ns=$(cd "$t" && OMP_NUM_THREADS=1 bin/yade -j 1 -n -x bench/step_breakdown.py "$n" "$STEPS" "$WARM" 2>/dev/null \
           | sed -n 's/.*ns_per_disk_step=\([0-9.]*\).*/\1/p')
      [ -n "$ns" ] || { echo "$t n=$n: no RESULT" >&2; exit 1; }
      tree=$([ "$t" = "$base" ] && echo base || echo new)
      echo "$tree n=$n ns_per_disk_step=$ns" | tee -a "$out"
    done
  done
done
python3 - "$out" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
for n in dict.fromkeys(r[1] for r in rows):
    b = [float(r[2].split('=')[1]) for r in rows if r[1] == n and r[0] == 'base']
    w = [float(r[2].split('=')[1]) for r in rows if r[1] == n and r[0] == 'new']
    ratios = [x / y for x, y in zip(b, w)]
    print(f"{n}: base / new per repeat {', '.join(f'{x:.3f}' for x in ratios)}; median {statistics.median(ratios):.3f}")
PY
rm -f "$out"
