#!/usr/bin/env bash
# The style files: every file of tools/style/checked.txt must be as clang-format formats it
# (.clang-format), and its .cpp files must pass clang-tidy (.clang-tidy) against the build's
# compile_commands.json. About 3 s of clang-tidy per file on an idle core.
source "$(dirname "$0")/lib.sh"
apt_ensure "${HEAVE_STYLE_PACKAGES[@]}"
[ -f "$HEAVE_BUILD/compile_commands.json" ] || heave_configure_and_build
cd "$HEAVE_ROOT"
mapfile -t files < <(grep -v '^#' tools/style/checked.txt | sed '/^$/d')
status=0
for f in "${files[@]}"; do
  [ -f "$f" ] || { echo "heave: style: $f is listed in tools/style/checked.txt but does not exist" >&2; status=1; continue; }
  if ! clang-format --dry-run --Werror "$f" 2>/dev/null; then
    echo "heave: style: $f is not formatted (clang-format -i $f):" >&2
    clang-format "$f" | diff "$f" - | head -20 >&2 || true
    status=1
  fi
done
tidy=()
for f in "${files[@]}"; do
  # Only sources the build compiles (the Python module is compiled with -DHEAVE_BUILD_PYTHON=ON).
  case "$f" in *.cpp) grep -q "\"file\": \"$HEAVE_ROOT/$f\"" "$HEAVE_BUILD/compile_commands.json" && tidy+=("$f") ;; esac
done
if [ ${#tidy[@]} -gt 0 ] && ! clang-tidy --quiet -p "$HEAVE_BUILD" "${tidy[@]}" 2>/dev/null; then
  echo "heave: style: clang-tidy found the problems above" >&2
  status=1
fi
[ $status -eq 0 ] && echo "heave: style: ${#files[@]} files formatted, ${#tidy[@]} passed clang-tidy"
exit $status
