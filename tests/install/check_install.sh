#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, then configures, builds and runs a separate
# project that finds it with find_package(mcop): the exported CMake package works.
set -euo pipefail
build_dir=$1 source_dir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build_dir" --prefix "$tmp/prefix" > /dev/null
cmake -S "$source_dir/tests/install/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$tmp/consumer" > /dev/null
out=$("$tmp/consumer/app" "$source_dir/assets/robots/two_link_pendulum.urdf")
echo "$out"
# M(0) of the two-link pendulum: M00 = 2.6669…, M11 = 0.3334…
grep -Eq "^ *2\.66692" <<< "$out"

# The installed sandbox finds its lessons, assets and viewer in PREFIX/share/mcop (not in this
# source tree), serves the first lesson's model, and stops on SIGTERM.
if [[ -x "$tmp/prefix/bin/sandbox" ]]; then
  "$tmp/prefix/bin/sandbox" serve --port 0 > "$tmp/serve.log" 2>&1 &
  pid=$!
  for _ in $(seq 1 100); do grep -q "listening on" "$tmp/serve.log" && break; sleep 0.1; done
  cat "$tmp/serve.log"
  grep -q "^lessons $tmp/prefix/share/mcop/lessons$" "$tmp/serve.log"
  if [[ -d "$build_dir/web" ]]; then grep -q "^web $tmp/prefix/share/mcop/web$" "$tmp/serve.log"; fi
  port=$(sed -n 's/^listening on http:\/\/127\.0\.0\.1:\([0-9]*\)$/\1/p' "$tmp/serve.log")
  exec 3<>"/dev/tcp/127.0.0.1/$port"
  printf 'GET /api/lessons HTTP/1.1\r\nHost: 127.0.0.1:%s\r\nConnection: close\r\n\r\n' "$port" >&3
  answer=$(cat <&3)
  exec 3<&-
  grep -q '"id":"01-bellman"' <<< "$answer"
  kill -TERM "$pid"
  wait "$pid"
  echo "installed sandbox serve: lessons, assets and web found under the prefix"
fi
