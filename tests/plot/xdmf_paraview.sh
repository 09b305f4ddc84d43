#!/bin/sh
# Runs a tiny scene and opens its snapshots.xdmf with ParaView (pvbatch): OUT CRATER SCENE CHECKER
set -eu
out="$1"; crater="$2"; scene="$3"; checker="$4"
rm -rf "$out"
"$crater" simulate "$scene" --set /resolution/spacing/value=0.5 --set /end_time/value=1 \
  --set '/output/snapshots/value=[0,0.5]' --out "$out" --quiet --threads 1 >/dev/null
exec env -u PYTHONHOME -u PYTHONPATH /usr/bin/pvbatch --force-offscreen-rendering "$checker" "$out"
