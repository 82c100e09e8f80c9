#!/usr/bin/env bash
# The browser tests drive Debian's Chromium through playwright-core (Playwright cannot
# download its own browser here). Install it when it is missing and we are allowed to.
set -eu
path="${CHROMIUM_PATH:-/usr/bin/chromium}"
if [ -x "$path" ]; then exit 0; fi
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
  echo "Chromium not found at $path: installing Debian's chromium package…"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
  exit 0
fi
echo "The browser tests need Chromium at $path (or set CHROMIUM_PATH)." >&2
echo "On Debian: sudo apt-get install chromium" >&2
exit 1
