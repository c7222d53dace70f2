#!/usr/bin/env bash
# stock_noise_off.sh AGENT_PORT MONITOR_PORT [LOGFILE]
#
# Starts the stock rcssserver3d 0.7.3 (the refserver recipe's start_server.sh) with the
# NAO's vision noise off and ground truth in See, and prints its pid: the server the
# noise-off recordings of tests/data/rcssserver3d-0.7.3/ (vision_*) were made with.
#
# The switch is the perceptor's own: RestrictedVisionPerceptor's `(addNoise false)` in
# rsg/agent/nao/naoneckhead.rsg (the head of nao.rsg and nao_hetero.rsg). With it the
# perceptor adds neither its gaussian noise nor its calibration offset (mError) to any
# flag, goal post, ball, body part or line; what is in view is then decided on the
# exact positions. The installed file stays stock: SimSpark's FileServer looks a file
# up in the server's working dir first, and start_server.sh (REF_GROUND_TRUTH=1) has
# written a copy there with mypos, myorien and ballpos on. The scene of a robot is read
# when its agent connects, so the copy edited here, after the server listens and
# before any agent connects, holds for every robot of this server.
#
# Environment: REF (the refserver build dir, required), RC3D_STOCK_TOOLS_DIR (the
# refserver scripts: start_server.sh), REF_SEED (default 7; with this noise off it
# draws only the unused calibration offset), REF_RUN_DIR as for start_server.sh.
set -euo pipefail

: "${REF:?set REF to the refserver build dir}"
TOOLS=${RC3D_STOCK_TOOLS_DIR:?set RC3D_STOCK_TOOLS_DIR to the refserver scripts folder}
AP=${1:?usage: stock_noise_off.sh AGENT_PORT MONITOR_PORT [LOGFILE]}
MP=${2:?usage: stock_noise_off.sh AGENT_PORT MONITOR_PORT [LOGFILE]}

RUN=${REF_RUN_DIR:-$REF/runs/$AP-$MP}
PID=$(REF_GROUND_TRUTH=1 REF_SEED=${REF_SEED:-7} REF_RUN_DIR="$RUN" \
      "$TOOLS/start_server.sh" "$AP" "$MP" ${3:+"$3"})
HEAD="$RUN/rsg/agent/nao/naoneckhead.rsg"
if ! grep -q '(addNoise true)' "$HEAD" 2>/dev/null; then
    echo "stock_noise_off.sh: no '(addNoise true)' in $HEAD to switch off" >&2
    "$TOOLS/stop_server.sh" "$PID" >&2 || true
    exit 1
fi
sed -i -e 's/(addNoise true)/(addNoise false)/' "$HEAD"
echo "$PID"
