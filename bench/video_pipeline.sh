#!/usr/bin/env bash
# End-to-end video benchmark: a clip rendered to MP4, against rendering alone and encoding alone.
# Usage: bench/video_pipeline.sh [CLIP] [FREEMORPH]   (defaults: clips/orbit.yaml, the Release build)
#   render : render every frame and hash it, writing nothing else (--hash)
#   encode : assemble the same frames, already on disk as PNG, into H.264 (freemorph encode)
#   total  : render straight to H.264 (rendering and encoding overlap through a bounded queue)
set -euo pipefail
cd "$(dirname "$0")/.."
clip=${1:-clips/orbit.yaml}
fm=${2:-build/release/tools/freemorph/freemorph}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
calc() { awk "BEGIN { printf \"%.6f\", $1 }"; }
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null 2>&1; t1=$(date +%s.%N); calc "$t1 - $t0"; }
range=$("$fm" info "$clip" | sed -n 's/^frames: \(.*\); what follows.*/\1/p')
"$fm" render "$clip" -o "$tmp/frame.####.png" --quiet
render=$(seconds "$fm" render "$clip" --hash "$tmp/render.framemd5" --quiet)
encode=$(seconds "$fm" encode "$tmp/frame.####.png" -o "$tmp/encode.mp4" --fps 24 --quiet)
total=$(seconds "$fm" render "$clip" -o "$tmp/total.mp4" --quiet)
frames=$(ls "$tmp"/frame.*.png | wc -l)
echo "clip: $clip, frames $range, $frames rendered"
echo "| stage | seconds | ms/frame |"
echo "|---|---:|---:|"
for stage in render encode total; do
  s=${!stage}
  printf '| %s | %.2f | %.1f |\n' "$stage" "$s" "$(calc "$s * 1000 / $frames")"
done
larger=$(calc "($render > $encode) ? $render : $encode")
printf 'total / max(render, encode) = %.3f\n' "$(calc "$total / $larger")"
