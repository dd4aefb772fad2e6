#!/usr/bin/env bash
# The browser test of cogsis-sim's replay.html (issue 13), called by .ci/run.
#
# Installs Debian's Chromium when it is missing (apt-get, as root or with passwordless sudo)
# and playwright-core at the version pinned in .ci/browser/package-lock.json (npm ci; no
# browser is ever downloaded), generates the replay pages of a default run
# (`experiment conflict`, both models) and of the three-need triad with five arms, and opens
# them headless (.ci/browser/test.mjs): no
# console errors, canvases drawn, time and decision change between the screenshots at the
# start and at the end. Works unattended (CI=true, no stdin).
#
#   bash .ci/browser-test.sh            # screenshots in target/browser-test/ (all of them)
#   bash .ci/browser-test.sh --docs     # also refresh the READMEs' screenshots in cogsis-sim/docs/
#                                       # (squeezed by pngquant if it is installed)
set -euo pipefail
cd "$(dirname "$0")/.."
started=$(date +%s)

docs=false
if [[ "${1:-}" == "--docs" ]]; then
    docs=true
fi

CHROMIUM="${CHROMIUM:-/usr/bin/chromium}"
if [[ ! -x "$CHROMIUM" ]]; then
    echo "==> installing Chromium from Debian's packages"
    if [[ "$(id -u)" -eq 0 ]]; then
        sudo=()
    elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
        sudo=(sudo -n)
    else
        echo "browser test: $CHROMIUM is missing and cannot be installed (not root, no passwordless sudo)" >&2
        exit 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -qq </dev/null
    "${sudo[@]}" apt-get install -y -qq --no-install-recommends chromium </dev/null >/dev/null
    CHROMIUM=/usr/bin/chromium
fi
# (Debian's launcher script may print a harmless warning of its own on stderr.)
"$CHROMIUM" --version 2>/dev/null

for tool in node npm; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "browser test: $tool is missing (Node.js 20 or later is needed)" >&2
        exit 1
    fi
done
# playwright-core at the pinned version; it downloads no browser (we use Debian's).
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1
pinned=$(node -p 'require("./.ci/browser/package.json").dependencies["playwright-core"]')
installed=$(node -p 'try { require("./.ci/browser/node_modules/playwright-core/package.json").version } catch { "" }')
if [[ "$installed" != "$pinned" ]]; then
    echo "==> installing playwright-core $pinned (.ci/browser, npm ci)"
    (cd .ci/browser && npm ci --no-audit --no-fund --loglevel=error </dev/null)
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cargo run --release -q -p cogsis-sim -- experiment conflict --out "$work/conflict" >"$work/run.log"
# Three needs and five arms: the page's needs, channels and arms come from its data.
cargo run --release -q -p cogsis-sim -- experiment triad -n 4 \
    --arms ensemble,ensemble-majority,wta --out "$work/triad" >>"$work/run.log"

shots="${CARGO_TARGET_DIR:-target}/browser-test"
rm -rf "$shots"
node .ci/browser/test.mjs --chromium "$CHROMIUM" --shots "$shots" \
    "$work/conflict/published/replay.html" "$work/conflict/intended/replay.html" \
    "$work/triad/replay.html" </dev/null
if $docs; then
    for shot in published-desktop-start published-desktop-end published-phone-end; do
        cp "$shots/replay-$shot.png" "cogsis-sim/docs/replay-$shot.png"
        if command -v pngquant >/dev/null 2>&1; then
            pngquant --quality 70-95 --speed 1 --force --ext .png "cogsis-sim/docs/replay-$shot.png"
        fi
    done
    echo "refreshed cogsis-sim/docs/replay-*.png"
fi
sizes=$(du -b "$work/conflict/published/replay.html" "$work/conflict/intended/replay.html" |
    awk '{printf "%s%s %.0f kB", (NR > 1 ? ", " : ""), $2, $1 / 1000}' | sed "s#$work/conflict/##g")
echo "browser test passed in $(($(date +%s) - started)) s (replay pages: $sizes)"
