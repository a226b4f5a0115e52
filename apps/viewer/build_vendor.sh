#!/usr/bin/env bash
# Regenerates apps/viewer/vendor/ (the third-party code `cfplan view` embeds) from the npm
# packages pinned in package.json/package-lock.json: three.js with OrbitControls and GLTFLoader,
# and cytoscape.js, bundled by esbuild into one minified IIFE that defines `CfplanVendor`, plus
# their licences. Needs Node.js, npm and the npm registry; the build and CI never run it, they
# embed the committed files.
#   bash apps/viewer/build_vendor.sh           # rewrite vendor/
#   bash apps/viewer/build_vendor.sh --check   # rebuild in a temporary folder, fail unless equal
set -euo pipefail
cd "$(dirname "$0")"
check=0
[ "${1:-}" = "--check" ] && check=1
npm ci --no-audit --no-fund --loglevel=error
out=vendor
if ((check)); then
  out="$(mktemp -d)"
  trap 'rm -rf "$out"' EXIT
fi
mkdir -p "$out"
node_modules/.bin/esbuild vendor_entry.js --bundle --minify --format=iife \
  --global-name=CfplanVendor --target=es2020 --legal-comments=eof \
  --log-level=warning --outfile="$out/cfplan_vendor.min.js"
cp node_modules/three/LICENSE "$out/LICENSE.three.txt"
cp node_modules/cytoscape/LICENSE "$out/LICENSE.cytoscape.txt"
{
  for p in three cytoscape esbuild; do
    echo "$p $(node -p "JSON.parse(require('fs').readFileSync('node_modules/$p/package.json')).version")"
  done
} > "$out/VERSIONS.txt"
if ((check)); then
  for f in cfplan_vendor.min.js LICENSE.three.txt LICENSE.cytoscape.txt VERSIONS.txt; do
    cmp -s "$out/$f" "vendor/$f" || { echo "build_vendor: vendor/$f differs from a fresh build" >&2; exit 1; }
  done
  echo "build_vendor: vendor/ matches a fresh build from the pinned packages"
else
  sha256sum vendor/cfplan_vendor.min.js
fi
