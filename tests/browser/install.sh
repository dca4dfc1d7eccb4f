#!/usr/bin/env bash
# Installs the browser tests' npm packages (package-lock.json) once: puppeteer-core only, which
# drives Debian's chromium and never downloads a browser.
set -euo pipefail
cd "$(dirname "$0")"
[ -f node_modules/puppeteer-core/package.json ] || npm ci --no-audit --no-fund --loglevel=error
