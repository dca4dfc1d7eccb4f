#!/usr/bin/env bash
# Importing a large DICOM series against reading its bytes: mricron-data's MRI head resampled
# (nearest) to 512x512x400 int16 (v * 8 - 1000, CT-like), written by samples/dicom/write_dicom.py
# as 400 files of 512 KiB (200 MiB), then, best of 3 each, with the page cache warm, with the
# series' files dropped from it, and (as root) with every cache dropped:
#   `cat` of the folder;
#   the series read into a volume, no file written (`volt.import_scan` from Python, timed inside);
#   the whole `volt import SERIES -o OUT.vdb` (the .vdb written, compressed), and its peak memory;
#   the same scan's NIfTI through `volt import`.
# Usage: bench/compare-dicom-import.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(cd "${1:-build}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source bench/best-time.sh

/usr/bin/python3 bench/resampled-mri.py "$work/big.nii"
/usr/bin/python3 samples/dicom/write_dicom.py "$work/big.nii" "$work/series"
echo "series: $(ls "$work/series" | wc -l) files, $(du -sm "$work/series" | cut -f1) MiB"

# Cold: the series' files dropped from the page cache (posix_fadvise DONTNEED), the programs and
# their libraries left in it - what reading the data costs; and (as root) every cache dropped.
evict() { sync; /usr/bin/python3 -c "
import glob, os
for f in glob.glob('$work/series/*'):
    fd = os.open(f, os.O_RDONLY); os.posix_fadvise(fd, 0, 0, os.POSIX_FADV_DONTNEED); os.close(fd)"; }
drop() { sync && echo 3 > /proc/sys/vm/drop_caches; }
read_series() {
    PYTHONPATH=$build/python /usr/bin/python3 -c "
import sys, time, volt
t = time.perf_counter(); volt.import_scan('$work/series'); print(time.perf_counter() - t)"
}
best_of() {  # best_of N FUNCTION: the least number FUNCTION prints in N runs, each after the mode's eviction
    local best=""
    for ((i = 0; i < $1; ++i)); do
        case $mode in
        "series cold") evict ;;
        "all cold") drop ;;
        esac
        local t
        t=$("$2")
        if [ -z "$best" ] || awk -v a="$t" -v b="$best" 'BEGIN { exit !(a < b) }'; then best=$t; fi
    done
    echo "$best"
}
cat_series() { local t0=$EPOCHREALTIME; cat "$work"/series/* > /dev/null; awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }'; }
import_series() {
    local t0=$EPOCHREALTIME
    /usr/bin/time -f "%M" -o "$work/peak" "$build/bin/volt" import "$work/series" -o "$work/out.vdb" > /dev/null 2>&1
    awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }'
}
import_nifti() { local t0=$EPOCHREALTIME; "$build/bin/volt" import "$work/big.nii" -o "$work/n.vdb" > /dev/null 2>&1; awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }'; }

printf '| cache | cat (s) | series read into a volume (s) | ratio | volt import, .vdb written (s) | ratio | peak (MiB) | NIfTI volt import (s) |\n'
printf '|---|---|---|---|---|---|---|---|\n'
cat "$work"/series/* "$work/big.nii" > /dev/null
for mode in warm "series cold" "all cold"; do
    [ "$mode" = "all cold" ] && [ ! -w /proc/sys/vm/drop_caches ] && continue
    c=$(best_of 3 cat_series)
    r=$(best_of 3 read_series)
    i=$(best_of 3 import_series)
    n=$(best_of 3 import_nifti)
    peak=$(awk '{ printf "%.0f", $1 / 1024 }' "$work/peak")
    awk -v k="$mode" -v c="$c" -v r="$r" -v i="$i" -v p="$peak" -v n="$n" \
        'BEGIN { printf "| %s | %.3f | %.3f | %.2f | %.3f | %.2f | %s | %.3f |\n", k, c, r, r / c, i, i / c, p, n }'
done
