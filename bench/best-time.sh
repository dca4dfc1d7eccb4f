# Sourced by the comparison scripts. best_time N CMD... prints the best wall time of N runs of
# CMD, its output discarded.
best_time() {
    local runs=$1 best=""
    shift
    for ((i = 0; i < runs; ++i)); do
        local t0=$EPOCHREALTIME
        "$@" > /dev/null 2>&1
        local t
        t=$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }')
        if [ -z "$best" ] || awk -v a="$t" -v b="$best" 'BEGIN { exit !(a < b) }'; then best=$t; fi
    done
    echo "$best"
}

# best_time_and_peak N CMD... prints "best_seconds peak_kib" of N runs of CMD: the wall time to
# the microsecond (GNU time's own is in hundredths), the peak from GNU time.
best_time_and_peak() {
    local runs=$1 best="" peak=0 file
    shift
    file=$(mktemp)
    for ((i = 0; i < runs; ++i)); do
        local t0=$EPOCHREALTIME
        /usr/bin/time -f "%M" -o "$file" "$@" > /dev/null 2>&1
        local t m
        t=$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }')
        read -r m < "$file"
        if [ -z "$best" ] || awk -v a="$t" -v b="$best" 'BEGIN { exit !(a < b) }'; then best=$t; fi
        [ "$m" -gt "$peak" ] && peak=$m
    done
    rm -f "$file"
    echo "$best $peak"
}
