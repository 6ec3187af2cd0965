#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The Debian package: `cpack -G DEB` from the already-built BUILD_DIR into a temporary folder, then
# its control data and contents (dpkg-deb --info, --field, --contents): every tool in /usr/bin,
# every manual page (when pandoc made them), the documentation and the workflow, nothing outside
# /usr and no file naming the build folder; and Depends must cover every shared library the tools
# link (each NEEDED library's Debian package, found with dpkg -S, is declared).
#   deb_test.sh BUILD_DIR SOURCE_DIR WORK_DIR MAN_PAGES(ON|OFF) TOOL...   (exit 77: no dpkg-dev)
set -euo pipefail
build=$(cd "$1" && pwd)
root=$(cd "$2" && pwd)
work=$3
man_pages=$4
shift 4
tools=("$@")
fail() { echo "deb test: $*" >&2; exit 1; }
for cmd in cpack dpkg-deb dpkg-shlibdeps readelf; do
  if ! command -v $cmd >/dev/null; then
    echo "deb test skipped: $cmd is not installed (Debian: dpkg-dev, binutils)"
    exit 77
  fi
done

# shellcheck source=tests/install/work_dir.sh
source "$(dirname "${BASH_SOURCE[0]}")/work_dir.sh"
cd "$work"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work" >cpack.log 2>&1 ||
  { cat cpack.log; fail "cpack failed"; }
debs=("$work"/morphkit_*.deb)
((${#debs[@]} == 1)) && [[ -f ${debs[0]} ]] || fail "expected one morphkit_*.deb in $work"
deb=${debs[0]}
echo "deb: $(basename "$deb"), $(stat -c %s "$deb") bytes"

dpkg-deb --info "$deb" >info.txt
for field in "Package: morphkit" "Version: [0-9.]+-1" "Architecture: $(dpkg --print-architecture)" \
             "Maintainer: .+" "Section: science" "Depends: .+" "Recommends: snakemake" \
             "Description: .+"; do
  grep -qE "^ $field\$" info.txt || { cat info.txt; fail "dpkg-deb --info has no '$field'"; }
done
depends=$(dpkg-deb --field "$deb" Depends)
[[ -n $depends ]] || fail "no Depends declared"
echo "deb: Depends: $depends"

dpkg-deb --contents "$deb" | awk '{print $6}' >contents.txt
outside=$(grep -v -E '^\./(usr/.*)?$' contents.txt || true)
[[ -z $outside ]] || fail "files outside /usr: $outside"
stray=$(grep -E '_CPack_Packages|/build/|CMakeFiles|\.o$|\.a$' contents.txt || true)
[[ -z $stray ]] || fail "build files in the package: $stray"
need() { grep -qx "./$1" contents.txt || fail "missing /$1"; }
for tool in "${tools[@]}"; do need "usr/bin/$tool"; done
extra=$(comm -23 <(sed -n 's|^\./usr/bin/\(.\+\)$|\1|p' contents.txt | sort) \
                 <(printf '%s\n' "${tools[@]}" | sort))
[[ -z $extra ]] || fail "unexpected files in /usr/bin: $extra"
pages=0
if [[ $man_pages == ON ]]; then
  for md in "$root"/docs/man/*.md; do need "usr/share/man/man1/$(basename "$md" .md).1"; pages=$((pages + 1)); done
fi
for f in doc/morphkit/README.md doc/morphkit/LICENSE doc/morphkit/formats.md \
         morphkit/workflow/Snakefile morphkit/workflow/config.yaml morphkit/scripts/batch.sh; do
  need "usr/share/$f"
done
echo "deb: ${#tools[@]} tools, $pages manual pages, the documentation and the workflow, all under /usr"

dpkg-deb -x "$deb" root
# Nothing may lead back to the build: no text file names it, no executable has it as RPATH.
while IFS= read -r -d '' f; do
  if [[ $(head -c 4 "$f" | od -An -c | tr -d ' ') == '177ELF' ]]; then
    ! readelf -d "$f" | grep -E '(RPATH|RUNPATH)' | grep -qF "$build" || fail "$f: RPATH into $build"
  elif grep -qF "$build" "$f"; then
    fail "packaged file $f names $build"
  fi
done < <(find root -type f -print0)
# Every shared library a tool needs must come from a declared dependency.
declare -A declared=()
for alt in $(sed 's/([^)]*)//g; s/[,|]/ /g' <<<"$depends"); do declared[$alt]=1; done
owner() {  # owner PATH: the package that ships PATH (dpkg knows it under /lib or /usr/lib)
  local c
  for c in "/usr${1#/usr}" "${1#/usr}" "$(readlink -f "$1")"; do
    dpkg -S "$c" 2>/dev/null | grep -v '^diversion' | head -n 1 | cut -d: -f1 | grep . && return
  done
  return 1
}
declare -A owners=()  # dpkg -S takes a third of a second: once per library
missing=()
for tool in "${tools[@]}"; do
  bin=root/usr/bin/$tool
  resolved=$(ldd "$bin")
  for lib in $(readelf -d "$bin" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
    path=$(awk -v lib="$lib" '$1 == lib && $2 == "=>" {print $3}' <<<"$resolved")
    [[ -n $path ]] || fail "$tool: $lib not found by ldd"
    if [[ -z ${owners[$path]:-} ]]; then
      owners[$path]=$(owner "$path") || fail "$tool: no Debian package ships $path"
    fi
    package=${owners[$path]}
    [[ -n ${declared[$package]:-} ]] || missing+=("$tool: $lib ($package)")
  done
done
((${#missing[@]} == 0)) || fail "libraries the tools link whose package is not in Depends: ${missing[*]}"
echo "deb: Depends covers every shared library the tools link"
