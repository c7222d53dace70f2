#!/usr/bin/env bash
# trace_replay.sh [--stock REF] [--tools DIR] [--steps N] [--out DIR] NAME
#
# Replays the stock capture tests/data/rcssserver3d-0.7.3/NAME into simserver-lite
# (and, with --stock, into a fresh stock rcssserver3d 0.7.3 of the refserver build
# REF) with libode_trace.so preloaded, then compares the two ODE traces with
# ./run fidelity ode_trace_diff: the first step in which the physics inputs or state
# differ, number for number.
#
#   --stock REF   the refserver build dir (the refserver build.sh); without it an
#                 existing OUT/stock_NAME.trace is reused
#   --tools DIR   the refserver scripts folder (replay.py, start_server.sh,
#                 stop_server.sh); default $RC3D_STOCK_TOOLS_DIR
#   --steps N     steps to trace (default 900)
#   --out DIR     where the traces and replies go (default /tmp/ode_trace)
#
# Needs build/release (simserver-lite and simserver-lite/fidelity/ode_trace).
set -euo pipefail

HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../../.." && pwd)
REF="" TOOLS=${RC3D_STOCK_TOOLS_DIR:-} STEPS=900 OUT=/tmp/ode_trace
while [ $# -gt 1 ]; do
    case "$1" in
        --stock) REF=$2; shift 2 ;;
        --tools) TOOLS=$2; shift 2 ;;
        --steps) STEPS=$2; shift 2 ;;
        --out) OUT=$2; shift 2 ;;
        *) echo "trace_replay.sh: unknown option $1" >&2; exit 2 ;;
    esac
done
NAME=${1:?usage: trace_replay.sh [--stock REF] [--tools DIR] [--steps N] [--out DIR] NAME}
if [ -z "$TOOLS" ]; then
    echo "trace_replay.sh: where are the refserver scripts (replay.py, start_server.sh)?" \
         "Give --tools DIR or set RC3D_STOCK_TOOLS_DIR" >&2
    exit 2
fi
CAPTURE="$ROOT/tests/data/rcssserver3d-0.7.3/$NAME"
LIB="$ROOT/build/release/simserver-lite/fidelity/ode_trace/libode_trace.so"
LITE="$ROOT/build/release/simserver-lite/simserver-lite"
for f in "$CAPTURE.sent.txt" "$LIB" "$LITE" "$TOOLS/replay.py"; do
    [ -e "$f" ] || { echo "trace_replay.sh: missing $f" >&2; exit 2; }
done
mkdir -p "$OUT"
# lost_command was recorded by a direct connection (See in 1, 4, 7, ...), the rest
# through record.py's staller start-up (See in 2, 5, 8, ...); tests/data README.
FIRST_SEE=2
[ "$NAME" = lost_command ] && FIRST_SEE=1

if [ -n "$REF" ]; then
    PID=$(cd "$TOOLS" && REF=$REF LD_PRELOAD=$LIB ODE_TRACE=$OUT/stock_$NAME.trace \
          ODE_TRACE_STEPS=$STEPS REF_GROUND_TRUTH=1 REF_SEED=7 ./start_server.sh 3720 3820)
    /usr/bin/python3 "$TOOLS/replay.py" --port 3720 --monitor-port 3820 --capture "$CAPTURE" \
        --out "$OUT/stock_$NAME.txt" > "$OUT/stock_$NAME.replay.log" 2>&1 || true
    (cd "$TOOLS" && REF=$REF ./stop_server.sh "$PID" > /dev/null)
fi

LD_PRELOAD=$LIB ODE_TRACE=$OUT/lite_$NAME.trace ODE_TRACE_STEPS=$STEPS \
    "$LITE" --agent-port 3721 --monitor-port 3821 --sync --noise off --ground-truth-in-see \
    --first-see "$FIRST_SEE" > "$OUT/lite_$NAME.log" 2>&1 &
LITE_PID=$!
trap 'kill $LITE_PID 2> /dev/null || true' EXIT
for _ in $(seq 50); do
    (exec 3<> /dev/tcp/127.0.0.1/3721) 2> /dev/null && break
    sleep 0.1
done
/usr/bin/python3 "$TOOLS/replay.py" --port 3721 --monitor-port 3821 --startup plain \
    --capture "$CAPTURE" --out "$OUT/lite_$NAME.txt" > "$OUT/lite_$NAME.replay.log" 2>&1 || true
kill $LITE_PID 2> /dev/null || true
wait $LITE_PID 2> /dev/null || true
trap - EXIT

[ -f "$OUT/stock_$NAME.trace" ] || { echo "trace_replay.sh: no $OUT/stock_$NAME.trace (--stock REF)" >&2; exit 2; }
PYTHONPATH="$ROOT/python" /usr/bin/python3 -m rc3d.fidelity.ode_trace_diff \
    "$OUT/stock_$NAME.trace" "$OUT/lite_$NAME.trace"
