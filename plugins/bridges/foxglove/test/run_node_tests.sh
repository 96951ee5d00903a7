#!/usr/bin/env bash
# Runs the Node tests of the Foxglove live view: installs the pinned packages (npm ci) into a
# build folder, then runs every *.test.mjs. Without the npm registry (an offline machine) the
# test is skipped (exit 77), not failed.
set -euo pipefail
source_dir=$1
work_dir=$2
mkdir -p "$work_dir"
cp "$source_dir"/package.json "$source_dir"/package-lock.json "$source_dir"/*.mjs "$work_dir"/
cd "$work_dir"
if ! npm ci --no-audit --no-fund --loglevel=error > npm-ci.log 2>&1; then
  echo "SKIP: npm ci failed (offline, or the registry is unreachable); see $work_dir/npm-ci.log:"
  tail -5 npm-ci.log
  exit 77
fi
exec node --test --test-concurrency=1 ./*.test.mjs
