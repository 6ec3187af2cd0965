#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `cmake --install BUILD --prefix P` into a temporary folder, then the tree is moved (an installed
# copy must find everything relative to itself) and used with PATH=P/bin:/usr/bin:/bin from a
# folder outside the build: every tool's --version, a two-tool pipeline, every manual page
# rendered by `man --warnings` with nothing on stderr (when pandoc made them), the documentation,
# and the batch workflow run by the installed P/share/morphkit/scripts/batch.sh (when snakemake is
# installed). Nothing installed may lead back to the build folder.
#   install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR MAN_PAGES(ON|OFF) TOOL...
set -euo pipefail
build=$(cd "$1" && pwd)
root=$(cd "$2" && pwd)
work=$3
man_pages=$4
shift 4
tools=("$@")
fail() { echo "install test: $*" >&2; exit 1; }

# shellcheck source=tests/install/work_dir.sh
source "$(dirname "${BASH_SOURCE[0]}")/work_dir.sh"
cmake --install "$build" --prefix "$work/staged" >"$work/install.log" 2>&1 ||
  { cat "$work/install.log"; fail "cmake --install failed"; }
mv "$work/staged" "$work/prefix"
p=$work/prefix
# Nothing may lead back to the build: no text file names it, no executable has it as RPATH
# (debug information, as in the sanitizer build, may name it: it is not used to run).
while IFS= read -r -d '' f; do
  if [[ $(head -c 4 "$f" | od -An -c | tr -d ' ') == '177ELF' ]]; then
    ! readelf -d "$f" | grep -E '(RPATH|RUNPATH)' | grep -qF "$build" || fail "$f: RPATH into $build"
  elif grep -qF "$build" "$f"; then
    fail "$f names $build"
  fi
done < <(find "$p" -type f -print0)

export PATH="$p/bin:/usr/bin:/bin"
unset MORPHKIT_BIN MORPHKIT_BUILD_DIR
cd "$work"

((${#tools[@]} > 0)) || fail "no tools given"
for tool in "${tools[@]}"; do
  [[ $(command -v "$tool") == "$p/bin/$tool" ]] || fail "$tool is not found in $p/bin"
  version=$("$tool" --version)
  [[ $version =~ ^$tool\ \(morphkit\)\ [0-9]+\.[0-9]+\.[0-9]+$ ]] ||
    fail "$tool --version printed '$version'"
done
extra=$(comm -23 <(ls "$p/bin") <(printf '%s\n' "${tools[@]}" | sort))
[[ -z $extra ]] || fail "unexpected files in $p/bin: $extra"
echo "install: ${#tools[@]} tools in P/bin, each answers --version"

s=$root/testdata/silhouettes
ct-triangulate "$s/human.png" "$s/airplane.png" --vertices 32 | ct-refine - --min-angle 15 \
  >refined.json
ct-eval refined.json --require "min_angle>=5" >eval.json
python3 -c 'import json, sys; r = json.load(open(sys.argv[1])); assert r["triangles"] > 0, r' \
  eval.json
echo "install: ct-triangulate | ct-refine, then ct-eval, from P/bin"

for f in README.md LICENSE formats.md; do
  [[ -s $p/share/doc/morphkit/$f ]] || fail "missing $p/share/doc/morphkit/$f"
done
for f in workflow/Snakefile workflow/config.yaml workflow/scripts/pair.sh scripts/batch.sh; do
  [[ -f $p/share/morphkit/$f ]] || fail "missing $p/share/morphkit/$f"
done
[[ -x $p/share/morphkit/workflow/scripts/pair.sh && -x $p/share/morphkit/scripts/batch.sh ]] ||
  fail "the workflow scripts are not executable"

if [[ $man_pages == ON ]]; then
  command -v man >/dev/null || fail "man is not installed (Debian: man-db)"
  pages=0
  for md in "$root"/docs/man/*.md; do
    name=$(basename "$md" .md)
    page=$p/share/man/man1/$name.1
    [[ -f $page ]] || fail "missing manual page $page"
    MANWIDTH=80 man --warnings -l "$page" >"$name.txt" 2>"$name.err" ||
      fail "man -l $page failed: $(cat "$name.err")"
    [[ ! -s $name.err ]] || fail "man --warnings -l $page: $(cat "$name.err")"
    grep -q '^NAME' "$name.txt" && grep -qE "^ +$name +- " "$name.txt" ||
      fail "$page has no NAME section for $name"
    pages=$((pages + 1))
  done
  for tool in "${tools[@]}"; do
    [[ -f $p/share/man/man1/$tool.1 ]] || echo "install: warning: $tool has no manual page"
  done
  echo "install: $pages manual pages render without warnings (man --warnings -l)"
else
  echo "install: manual pages skipped (pandoc was not found at configure time)"
fi

if command -v snakemake >/dev/null 2>&1; then
  mkdir shapes
  cp "$s/human.png" shapes/pair_human.png
  cp "$s/airplane.png" shapes/pair_airplane.png
  # Neither P/bin on PATH nor MORPHKIT_BIN: the workflow finds the tools next to itself.
  PATH=/usr/bin:/bin "$p/share/morphkit/scripts/batch.sh" shapes --cores 2 --quiet \
    --config out=batch vertices=24 frames=4 render=false >batch.log 2>&1 ||
    { cat batch.log; fail "the installed batch.sh failed"; }
  python3 - batch/summary.csv <<'PY' || { cat batch.log; fail "batch summary"; }
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert sorted(r["pair"] for r in rows) == ["pair_airplane__pair_human",
                                           "pair_human__pair_airplane"], rows
assert all(r["status"] == "ok" for r in rows), rows
PY
  echo "install: the installed batch.sh ran the workflow on 2 pairs with the tools of P/bin"
else
  echo "install: batch workflow skipped (snakemake is not installed)"
fi
