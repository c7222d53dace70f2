#!/usr/bin/env bash
# Starts a team of rc3d-agent --soccer players against a SimSpark server, in the
# foreground; exits when every player has exited; SIGINT/SIGTERM stop them all.
#   start_team.sh --agent PATH --host HOST --port PORT [--team NAME] [--players N] [--log-dir DIR]
# (./run team passes --agent.) The players always send (syn): a server in sync mode
# needs it and one in real time ignores it (docs/protocol.md §2.3).
set -uo pipefail

usage() {
  cat <<'USAGE'
usage: ./run team --host HOST --port PORT [--team NAME] [--players N] [--log-dir DIR]
  --host HOST     server address (default 127.0.0.1)
  --port PORT     agent port (default 3100)
  --team NAME     team name (default rc3d); the first team to init plays left
  --players N     players 1..N (default 11)
  --log-dir DIR   one log per player: DIR/player<N>.log (default: no logs, stderr
                  of the players is dropped)
Robot types by number, within the league's limits (at most 7 of a type, at least
3 types, the two most used at most 9): 1-3, 6-8, 11 type 0; 4, 5 type 4; 9, 10 type 1.
USAGE
}

AGENT="" HOST=127.0.0.1 PORT=3100 TEAM=rc3d PLAYERS=11 LOG_DIR=""
while [ $# -gt 0 ]; do
  case "$1" in
    --agent) AGENT=$2; shift 2 ;;
    --host) HOST=$2; shift 2 ;;
    --port) PORT=$2; shift 2 ;;
    --team) TEAM=$2; shift 2 ;;
    --players) PLAYERS=$2; shift 2 ;;
    --log-dir) LOG_DIR=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "start_team: unknown option $1" >&2; usage >&2; exit 2 ;;
  esac
done
if [ -z "$AGENT" ] || [ ! -x "$AGENT" ]; then
  echo "start_team: no rc3d-agent at '$AGENT' (./run build first)" >&2
  exit 2
fi
case "$PLAYERS" in ''|*[!0-9]*) echo "start_team: --players $PLAYERS: expected 1-11" >&2; exit 2 ;; esac
if [ "$PLAYERS" -lt 1 ] || [ "$PLAYERS" -gt 11 ]; then
  echo "start_team: --players $PLAYERS: expected 1-11" >&2
  exit 2
fi
[ -n "$LOG_DIR" ] && mkdir -p "$LOG_DIR"

# Robot type of each uniform number (index 1-11).
TYPES=(- 0 0 0 4 4 0 0 0 1 1 0)

PIDS=()
stop_all() {
  trap - INT TERM
  for pid in "${PIDS[@]}"; do kill -TERM "$pid" 2>/dev/null; done
  wait
  exit 130
}
trap stop_all INT TERM

for ((unum = 1; unum <= PLAYERS; unum++)); do
  args=(--soccer --sync --host "$HOST" --port "$PORT" --team "$TEAM" --unum "$unum"
        --type "${TYPES[$unum]}" --kickoff-timeout-s 0 --read-timeout-ms 30000)
  if [ -n "$LOG_DIR" ]; then
    "$AGENT" "${args[@]}" >"$LOG_DIR/player$unum.log" 2>&1 &
  else
    "$AGENT" "${args[@]}" --quiet >/dev/null 2>&1 &
  fi
  PIDS+=($!)
  # The server takes one init at a time; a short gap keeps the numbers in order.
  sleep 0.1
done

status=0
for pid in "${PIDS[@]}"; do
  wait "$pid" || status=1
done
exit $status
