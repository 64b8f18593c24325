#!/usr/bin/env bash
# Debian packages the project uses beyond PyPI: Graphviz (to draw the diagram) and, for the
# tests, Chromium (the report's browser test). Installs what is missing when it can (root, or
# sudo); otherwise says what is missing and carries on (the diagram falls back to .dot text,
# and the tests that need these skip outside CI).
set -uo pipefail
packages=("$@")
missing=()
for pkg in "${packages[@]}"; do
  case "$pkg" in
    graphviz) command -v dot >/dev/null 2>&1 || missing+=(graphviz) ;;
    chromium) command -v chromium >/dev/null 2>&1 || missing+=(chromium) ;;
  esac
done
[ ${#missing[@]} -eq 0 ] && exit 0
if [ "$(id -u)" = 0 ]; then
  sudo=""
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
  sudo="sudo"
else
  echo "note: not installing ${missing[*]} (needs root); install them with apt-get" >&2
  exit 0
fi
echo "installing ${missing[*]} with apt-get ..." >&2
$sudo apt-get update -qq && $sudo env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y -qq "${missing[@]}" >/dev/null
