#!/usr/bin/env bash
# Regenerate the tracks of every normal-driving video of shared/data with the shipped front-end
# (xen track: CenterNet-MobileNetV3 detector + ByteTrack, at the 10 Hz model rate) into a cache folder outside
# the repository (derived data): <out>/<clip>.tracks.csv, plus <out>/counts.csv (clip, frames, boxes, tracks).
# Never run on shared/data/dad (the real-crash evaluation): it is not in the list below.
#
#   scripts/make_normal_tracks.sh [DATA=../shared/data] [OUT=/work/cache/tracks]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
data="${1:-$here/../shared/data}"
out="${2:-/work/cache/tracks}"
py="${PYTHON:-python}"   # the project's venv python; PYTHONPATH must reach xen_core
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
mkdir -p "$out"
# source spec (video, or frame folder @fps) and clip name
sources=(
  "$data/normal_driving/road_highway_640x360_30fps.mp4"
  "$data/normal_driving/driving_highway_640x360_24fps.mp4"
  "$data/normal_driving/kitti_raw_2011_09_26_10fps@10"
  "$data/normal_driving/camvid_0016E5_15fps@15"
  "$data/udacity/solidWhiteRight.mp4"
)
for v in "$data"/normal_driving/udacity_extra/*; do
  case "$v" in *.mp4|*.avi|*.mov|*.mkv) sources+=("$v") ;; esac
  [ -d "$v" ] && sources+=("$v@25")
done
echo "clip,frames,boxes,tracks" > "$out/counts.csv"
for s in "${sources[@]}"; do
  path="${s%@*}"
  name="$(basename "$path")"; name="${name%.*}"
  case "$path" in */dad/*) echo "refusing to track DAD clip $path" >&2; exit 2 ;; esac
  csv="$out/$name.tracks.csv"
  line="$("$py" -c 'import sys; from xen_core.cli import main; sys.exit(main(sys.argv[1:]))' \
          track "$s" -o "$csv" --no-progress "${@:3}")"
  echo "$line"
  frames="$(echo "$line" | sed -E 's/^xen track: ([0-9]+) frames.*/\1/')"
  boxes="$(tail -n +2 "$csv" | wc -l)"
  tracks="$(tail -n +2 "$csv" | cut -d, -f2 | sort -u | wc -l)"
  echo "$name,$frames,$boxes,$tracks" >> "$out/counts.csv"
done
column -s, -t < "$out/counts.csv"
