#!/usr/bin/env bash
# ctest test_manual: the HTML manual built and every page of it opened in a real browser.
#
#   tools/test-manual.sh [OUTDIR]       (default: build/doc/html, where cmake --install finds it)
#
# 1. tools/build-doc.sh OUTDIR (Sphinx, warnings are errors);
# 2. every page of doc/ (*.rst, *.md but README.md) has its HTML page;
# 3. tools/check-manual.py --self-test: the checker finds the defects planted in a small
#    synthetic tree (a missing image, a broken link, ...), so a pass below means something;
# 4. tools/check-manual.py --mode both OUTDIR: every page in headless Chromium, served over
#    http and opened as file://: no console error, every image decoded, every internal link
#    and anchor resolves, the math typeset by MathJax, nothing asked of the network.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$top/build/doc/html}
py=/usr/bin/python3

t0=$(date +%s)
"$top/tools/build-doc.sh" "$out"
t1=$(date +%s)

missing=0
for src in "$top"/doc/*.rst "$top"/doc/*.md; do
  name=$(basename "$src"); name=${name%.*}
  [ "$name" = README ] && continue
  if [ ! -f "$out/$name.html" ]; then
    echo "test-manual: doc/$(basename "$src") has no page $out/$name.html" >&2
    missing=1
  fi
done
[ $missing = 0 ] || exit 1

"$py" "$top/tools/check-manual.py" --self-test
t2=$(date +%s)
"$py" "$top/tools/check-manual.py" --mode both "$out"
t3=$(date +%s)
echo "test-manual: passed; build $((t1 - t0)) s, checker self-test $((t2 - t1)) s," \
     "$(cd "$out" && find . -name '*.html' -not -path './_*' | wc -l) pages checked twice in $((t3 - t2)) s"
