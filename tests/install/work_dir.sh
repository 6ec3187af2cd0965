# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by the install tests: a fresh work folder $work (made absolute), and the build's
# install_manifest.txt, which installing overwrites, kept as it was (the user's own install).
# Needs $build and $work; sets an EXIT trap.
rm -rf "$work"
mkdir -p "$work"
work=$(cd "$work" && pwd)
manifest=$build/install_manifest.txt
if [[ -f $manifest ]]; then
  cp -p "$manifest" "$work/install_manifest.saved"
  trap 'mv -f "$work/install_manifest.saved" "$manifest"' EXIT
else
  trap 'rm -f "$manifest"' EXIT
fi
