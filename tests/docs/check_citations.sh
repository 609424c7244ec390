#!/usr/bin/env bash
# Every document the sources cite is in the repository, and every heading they cite is one of
# its headings.
#
# Scans the text files under compiler/ runtime/ tests/ tools/ models/ examples/ cmake/ for
# citations of Markdown documents (`docs/design.md`, `README.md`, `../README.md`) and, after a
# citation, for the headings it names in quotes: `(docs/formats.md, "MATRIXx FSAVE")`, also
# several (`, "A" and "B"`) and a quote that continues on the next comment line. A document
# resolves against the repository root, docs/, or the citing file's folder and the folders
# above it up to the root. A heading is a Markdown heading line (`#`..`######`) of that
# document; the cited text is the heading itself or its start up to a ":" or a " (" (`"Units"`
# names `### Units`; `"Generated model step"` names `## Generated model step (issue 6)`).
#
# Usage: check_citations.sh [REPO_ROOT]. Prints FILE:LINE: what is wrong for each bad citation
# and exits 1 when there is one, 0 otherwise.
set -euo pipefail

root=$(cd "${1:-$(dirname "$0")/../..}" && pwd)
cd "$root"

# Text files only (grep -I skips binary ones); build folders are not sources.
mapfile -t files < <(grep -rIl --exclude-dir=build --exclude-dir=.git '\.md' \
  compiler runtime tests tools models examples cmake 2>/dev/null | sort)

status=0
for file in "${files[@]}"; do
  # The citations of one file, as "LINE<TAB>DOCUMENT<TAB>HEADING" (HEADING empty when none is
  # cited). A line is read together with the next one, its comment marker removed, so that a
  # quoted heading broken across two comment lines is read whole.
  while IFS=$'\t' read -r line document heading; do
    dir=$(dirname "$file")
    resolved=""
    for candidate in "$document" "docs/$document"; do
      [[ -f "$candidate" ]] && { resolved=$candidate; break; }
    done
    while [[ -z "$resolved" ]]; do
      [[ -f "$dir/$document" ]] && { resolved="$dir/$document"; break; }
      [[ "$dir" == "." || "$dir" == "/" ]] && break
      dir=$(dirname "$dir")
    done
    if [[ -z "$resolved" ]]; then
      echo "$file:$line: cites $document, which is not in the repository"
      status=1
      continue
    fi
    [[ -z "$heading" ]] && continue
    if ! awk -v want="$heading" '
        /^#+ / {
          text = $0; sub(/^#+ +/, "", text); sub(/ +#* *$/, "", text)
          if (text == want) found = 1
          if (index(text, want) == 1) {
            rest = substr(text, length(want) + 1)
            if (rest ~ /^(:| \()/) found = 1
          }
        }
        END { exit found ? 0 : 1 }' "$resolved"; then
      echo "$file:$line: cites \"$heading\" in $document, which has no such heading"
      status=1
    fi
  done < <(awk '
      function strip(s) { sub(/^[ \t]*(\/\/+|#+|\*|;+)?[ \t]*/, "", s); return s }
      { lines[NR] = $0 }
      END {
        for (n = 1; n <= NR; ++n) {
          text = lines[n]
          first = length(text)
          if (n < NR) text = text " " strip(lines[n + 1])
          rest = text; offset = 0
          while (match(rest, /[A-Za-z0-9_.\/-]*[A-Za-z0-9_-]\.md([^A-Za-z0-9_]|$)/)) {
            start = offset + RSTART
            doc = substr(rest, RSTART, RLENGTH)
            if (doc ~ /[^A-Za-z0-9_]$/) doc = substr(doc, 1, length(doc) - 1)
            after = substr(rest, RSTART + length(doc))
            offset += RSTART + length(doc) - 1
            rest = after
            if (start > first) break  # begins on the next line: reported there
            count = 0
            while (match(after, /^(,| and) "[^"]*"/)) {
              quoted = substr(after, RSTART, RLENGTH)
              sub(/^(,| and) "/, "", quoted); sub(/"$/, "", quoted)
              printf "%d\t%s\t%s\n", n, doc, quoted
              ++count
              after = substr(after, RLENGTH + 1)
            }
            if (count == 0) printf "%d\t%s\t\n", n, doc
          }
        }
      }' "$file")
done
exit $status
