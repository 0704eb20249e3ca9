#!/usr/bin/env bash
# The repository stands on its own sources: no tracked file may cite documents that are
# not in it, the private digest (a standalone upper-case word) or the private design notes
# file. Thesis references go by section, equation, table or listing number and
# docs/sources.md; design references go to docs/architecture.md.
# The two names are put together at run time, so this script does not match itself.
set -euo pipefail
src=$1
digest="SP""EC"
notes="DES""IGN"'\.md'
pattern="\\b${digest}\\b|${notes}"

# The pattern must catch what it is for and spare identifiers that merely contain it.
grep -q -E "$pattern" <<<"see ${digest} section 4" || { echo "pattern misses '${digest} section 4'"; exit 1; }
grep -q -E "$pattern" <<<"(DES""IGN.md)" || { echo "pattern misses the notes file"; exit 1; }
if grep -q -E "$pattern" <<<"RegisterSpec ScenarioSpec AF_UN${digest} ${digest}IAL"; then
  echo "pattern matches identifiers"; exit 1
fi

list_files() {
  if command -v git >/dev/null && git -C "$src" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git -C "$src" ls-files -z
  else
    (cd "$src" && find . \( -name .git -o -name node_modules -o -name 'build' -o -name 'build-*' \) \
      -prune -o -type f -print0)
  fi
}

# -s: a tracked file deleted in the working tree is not an error; -I: skip binaries.
if hits=$(cd "$src" && list_files | xargs -0 -r grep -n -s -I -E "$pattern"); then
  echo "files cite documents that are not in the repository:"
  echo "$hits"
  exit 1
fi
echo "sources self-contained: ok"
