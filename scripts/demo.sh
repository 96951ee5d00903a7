#!/usr/bin/env bash
# Quick start 1: install the dependencies, build, and run the default world on a sample goal
# and a sample command (the first command trains and caches the grounder's model).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
strata="${STRATA_BUILD_DIR:-$root/build}/bin/strata"
echo
echo "== strata run worlds/cleanup.yaml --goal \"L2 blockInRegion block0 roomIsBlue\" --png out/demo_goal.png"
mkdir -p "$root/out"
"$strata" run "$root/worlds/cleanup.yaml" --goal "L2 blockInRegion block0 roomIsBlue" --png "$root/out/demo_goal.png"
echo
echo "== strata run worlds/cleanup.yaml --command \"take the chair to the green room\""
"$strata" run "$root/worlds/cleanup.yaml" --command "take the chair to the green room" --png "$root/out/demo_command.png"
echo
echo "pictures: out/demo_goal.png out/demo_command.png"
