# SPDX-License-Identifier: GPL-3.0-or-later
# The preamble the evaluation scripts share. Source it after setting `root` (the repository root):
#   source "$root/scripts/lib/eval-common.sh"
# It sets `build` (MORPHKIT_BUILD_DIR, default build/, relative paths taken from the root) and
# `bin` ($build/bin), and defines:
#   eval_require SCRIPT FILE...   exit 2 with "SCRIPT: build first (FILE)" unless every FILE is
#                                 an executable
#   eval_work SCRIPT KEEP [DIR]   sets `work` to DIR (created) or to a new temporary folder, and
#                                 deletes it on exit unless KEEP is 1 or DIR was given
build="${MORPHKIT_BUILD_DIR:-build}"
[[ "$build" = /* ]] || build="$root/$build"
bin="$build/bin"

eval_require() {
  local script="$1" file
  shift
  for file in "$@"; do
    [[ -x "$file" ]] || { echo "$script: build first ($file)" >&2; exit 2; }
  done
}

eval_work() {
  local script="$1" keep_it="$2" dir="${3:-}"
  if [[ -n "$dir" ]]; then
    mkdir -p "$dir"
    work="$dir"
    return
  fi
  work="$(mktemp -d "${TMPDIR:-/tmp}/$script.XXXXXX")"
  if ((keep_it == 0)); then trap 'rm -rf "$work"' EXIT; fi
}
