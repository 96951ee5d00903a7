#!/usr/bin/env bash
# Out-of-tree plugin against an installed SDK: install, build the example, load it, use it.
set -euo pipefail
build_dir=$1 source_dir=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
prefix="$work/prefix"

cmake --install "$build_dir" --prefix "$prefix" > "$work/install.log"
test -f "$prefix/lib/cmake/strata/strataConfig.cmake" || { echo "FAIL: no strataConfig.cmake installed"; exit 1; }

cmake -S "$source_dir/examples/keyword_grounder" -B "$work/example" -G Ninja \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_INSTALL_PREFIX="$prefix" > "$work/configure.log"
cmake --build "$work/example" > "$work/build.log"
cmake --install "$work/example" > /dev/null
plugin="$prefix/lib/strata/plugins/strata_plugin_keyword.so"
test -f "$plugin" || { echo "FAIL: example plugin not installed at $plugin"; exit 1; }

# The installed program finds the installed plugin on its own (no STRATA_PLUGIN_PATH).
unset STRATA_PLUGIN_PATH
listing=$("$prefix/bin/strata" plugins --json)
echo "$listing" | grep -q '"name": "keyword"' || { echo "FAIL: installed strata does not list the keyword plugin"; echo "$listing"; exit 1; }
echo "$listing" | grep -q "$prefix/lib/strata/plugins/strata_plugin_keyword.so" || { echo "FAIL: wrong path"; exit 1; }

# Use it: a world whose grounder is the third-party plugin, with a model trained on first run.
world="$work/keyword_world.yaml"
sed -e "s#@MODEL@#$work/keyword.model#" "$source_dir/tests/install/keyword_world.yaml.in" > "$world"
out=$("$prefix/bin/strata" run "$world" --command "please go into the green room" --json --corpus "$source_dir/corpus")
echo "$out"
echo "$out" | grep -q '"reached":true' || { echo "FAIL: command not executed"; exit 1; }
echo "$out" | grep -q '"grounded":"agentInRegion agent0 room1"' || { echo "FAIL: wrong grounding"; exit 1; }
test -f "$work/keyword.model" || { echo "FAIL: model not cached"; exit 1; }
echo "PASS: out-of-tree plugin built against the installed SDK, loaded and used"
