# Sourced by the comparison scripts: best_time N CMD... prints the best wall time of N runs of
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
