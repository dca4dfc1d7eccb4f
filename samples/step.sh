# Sourced by the samples' scripts: `step NAME COMMAND...` runs the command and prints its wall time
# as "LABEL: NAME  1.23 s", LABEL being the script's $label.
step() {
    local name=$1 start
    start=$(date +%s.%N)
    shift
    "$@"
    awk -v l="$label" -v n="$name" -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%s: %-8s %6.2f s\n", l, n, b - a }'
}
