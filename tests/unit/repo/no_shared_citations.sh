#!/usr/bin/env bash
# Fails when a tracked file cites the developers' background folder that sits beside the
# repository: a clone has no such folder, so what a file needs from it belongs in docs/.
#
#   tests/unit/repo/no_shared_citations.sh SOURCE_DIR
#
# The patterns are those of the developers' before-stop check: the folder's name after "../",
# or followed by one of its three entries. They are assembled from parts below, so this file
# does not cite the folder itself.
set -u
src=${1:?usage: no_shared_citations.sh SOURCE_DIR}

folder=shared
entries='seed\|reference\|DESIGN'
outside="\.\./$folder/"
named="\b$folder/\($entries\)"

# A pattern that stopped matching would pass every tree: prove both still catch a citation.
for sample in "see ../$folder/notes.txt" "see $folder/seed/x.txt" "see $folder/reference/x.md" \
              "see $folder/DESIGN.md"; do
  if ! printf '%s\n' "$sample" | grep -q -e "$outside" -e "$named"; then
    echo "no_shared_citations: the pattern no longer matches '$sample'; fix this script" >&2
    exit 1
  fi
done

top=$(git -C "$src" rev-parse --show-toplevel 2>&1) || {
  echo "no_shared_citations: cannot list the tracked files of $src: it is not a git checkout," \
       "or git is missing (git says: $top)." >&2
  echo "  This test reads the tracked files with git ls-files; run it in a clone of the repository." >&2
  exit 1
}
if [[ $(cd "$top" && pwd -P) != $(cd "$src" && pwd -P) ]]; then
  echo "no_shared_citations: $src is not the top of its git checkout ($top is);" \
       "its files may not be the repository's. Run the test from a clone of the repository." >&2
  exit 1
fi
tracked=$(git -C "$src" ls-files | wc -l)
if ((tracked == 0)); then
  echo "no_shared_citations: git ls-files lists no file in $src; nothing would be checked." >&2
  exit 1
fi

# git grep searches exactly the tracked files (git ls-files), as they are in the work tree.
cites=$(git -C "$src" grep -n -I -e "$outside" -e "$named" -- . 2>&1)
status=$?
if ((status == 0)); then
  echo "no_shared_citations: tracked files cite the folder beside the repository, which a clone" \
       "does not have. Put what they need into docs/ (docs/architecture.md," \
       "docs/firmware-reference.md, docs/motion-stack.md) and cite that instead:" >&2
  printf '%s\n' "$cites" >&2
  exit 1
fi
if ((status != 1)); then
  echo "no_shared_citations: git grep failed in $src: $cites" >&2
  exit 1
fi
echo "no_shared_citations: none of the $tracked tracked files cites it"
