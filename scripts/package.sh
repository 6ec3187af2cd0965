#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds (scripts/setup.sh) and packs the tools, manual pages, documentation and workflow into a
# Debian package with CPack: out/package/morphkit_<version>-1_<arch>.deb, its Depends computed by
# dpkg-shlibdeps (docs/install.md). Install it with `sudo apt install ./out/package/morphkit_*.deb`.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/setup.sh
build="${MORPHKIT_BUILD_DIR:-build}"
mkdir -p out/package
# cpack rewrites $build/install_manifest.txt (with /usr paths): keep the one of a cmake --install.
manifest=$build/install_manifest.txt
if [[ -f $manifest ]]; then
  cp -p "$manifest" out/package/install_manifest.saved
  trap 'mv -f out/package/install_manifest.saved "$manifest"' EXIT
else
  trap 'rm -f "$manifest"' EXIT
fi
rm -f out/package/morphkit_*.deb
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$PWD/out/package" >out/package/cpack.log 2>&1 ||
  { tail -n 30 out/package/cpack.log; echo "package: cpack failed (log: out/package/cpack.log)" >&2; exit 1; }
rm -rf out/package/_CPack_Packages
deb=$(ls out/package/morphkit_*.deb)
echo "package: $deb"
dpkg-deb --field "$deb" Package Version Architecture Depends
