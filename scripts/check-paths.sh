#!/usr/bin/env bash
# Every repository path named in a comment or a document exists: a reference to a moved or
# removed file fails here. Paths are words starting with a top-level folder of the repository
# (src/, include/, docs/, ...); patterns with <, *, { or $ are skipped, and so are paths
# inside ../shared (test::shared_path).
set -euo pipefail
cd "$(dirname "$0")/.."
status=0
roots='apps|bench|cmake|data|docs|fuzz|include|python|scripts|src|tests|\.ci'
while IFS=: read -r file line word; do
  path=${word%%[.,;:)\`\'\"]}
  path=${path%%[.,;:)\`\'\"]}
  case "$path" in *'<'* | *'*'* | *'{'* | *'$'*) continue ;; esac
  if [[ ! -e "$path" ]]; then
    echo "check-paths: $file:$line: '$path' does not exist" >&2
    status=1
  fi
done < <(git ls-files '*.cpp' '*.hpp' '*.md' '*.sh' '*.txt' '*.py' '.ci/*' |
         xargs grep -nE "(^|[^A-Za-z0-9_./-])($roots)/" | grep -v "shared_path(" |
         grep -oE "^[^:]+:[0-9]+:|(^|[^A-Za-z0-9_./-])($roots)/[A-Za-z0-9_./<>*{}\$-]*" |
         awk '/^[^:]+:[0-9]+:$/ { where = $0; next } { print where $0 }' |
         sed -E "s/:([^A-Za-z0-9_.]*)(($roots)\/)/:\2/")
exit $status
