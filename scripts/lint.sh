#!/usr/bin/env bash
# Checks the C++ sources against the project's .clang-format and .clang-tidy.
#   ./scripts/lint.sh              every tracked .h/.cc file: format, then clang-tidy (slow: ~20 min
#                                  on 2 cores, most of it parsing Eigen and MuJoCo headers)
#   ./scripts/lint.sh FILE...      only these files
#   ./scripts/lint.sh --changed    only files changed since origin/main (or the last commit)
#   ./scripts/lint.sh --format     formatting only (seconds)
#   ./scripts/lint.sh --no-tidy-tests  every file formatted, clang-tidy outside tests/ only (half
#                                  the time; CI's form, which keeps CI within its time budget)
# clang-tidy reads build/compile_commands.json (BUILD_DIR overrides); it is configured first if
# missing. Exit code 1 when any file needs formatting or has a clang-tidy warning.
set -euo pipefail
cd "$(dirname "$0")/.."

format_only=0
tidy_tests=1
files=()
for arg in "$@"; do
  case "$arg" in
    --format) format_only=1 ;;
    --no-tidy-tests) tidy_tests=0 ;;
    --changed)
      base=$(git rev-parse -q --verify origin/main 2>/dev/null || git rev-parse HEAD~1)
      mapfile -t changed < <(git diff --name-only --diff-filter=d "$base" -- '*.h' '*.cc')
      files+=("${changed[@]}")
      [ ${#changed[@]} -gt 0 ] || { echo "lint: no C++ file changed since $base"; exit 0; }
      ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    -*) echo "lint.sh: unknown option '$arg' (try --help)" >&2; exit 2 ;;
    *) [ -f "$arg" ] || { echo "lint.sh: no such file '$arg'" >&2; exit 2; }; files+=("$arg") ;;
  esac
done
[ ${#files[@]} -gt 0 ] || mapfile -t files < <(git ls-files '*.h' '*.cc')

status=0
echo "lint: clang-format on ${#files[@]} files"
if ! clang-format --dry-run -Werror "${files[@]}"; then
  echo "lint: run clang-format -i on the files above" >&2
  status=1
fi
[ "$format_only" -eq 0 ] || exit "$status"

build_dir=${BUILD_DIR:-build}
if [ ! -f "$build_dir/compile_commands.json" ]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
# Headers are checked through the sources that include them (HeaderFilterRegex).
# Sources outside this build (the libfranka backend without libfranka) are listed, not checked;
# forbidden_include_check.cc is meant not to compile (MuJoCo inside the controller library).
mapfile -t sources < <(printf '%s\n' "${files[@]}" | grep -E '\.cc$' |
  grep -v '^tests/controller/forbidden_include_check\.cc$' |
  { if [ "$tidy_tests" -eq 1 ]; then cat; else grep -v '^tests/' || true; fi; } | while read -r f; do
  if grep -qF "\"file\": \"$PWD/$f\"" "$build_dir/compile_commands.json"; then echo "$f"; else
    echo "lint: $f is not compiled in $build_dir, skipped" >&2; fi; done || true)
echo "lint: clang-tidy on ${#sources[@]} sources (${build_dir}/compile_commands.json)"
report=$(mktemp)
trap 'rm -f "$report"' EXIT
if [ ${#sources[@]} -gt 0 ]; then
  printf '%s\n' "${sources[@]}" |
    xargs -P "$(nproc)" -n 4 clang-tidy -p "$build_dir" --quiet 2>/dev/null |
    grep -E '^[^ ].*(warning|error):' | sort -u >"$report" || true
fi
if [ -s "$report" ]; then
  cat "$report"
  echo "lint: $(wc -l <"$report") clang-tidy findings" >&2
  status=1
else
  echo "lint: clang-tidy clean"
fi
exit "$status"
