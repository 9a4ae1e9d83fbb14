#!/usr/bin/env bash
# Build the TRIBO-SPH manual as HTML from doc/ (the style pages, the model and developer
# pages, the file formats, results.md and performance.md with their figures).
#
#   tools/build-doc.sh [OUTDIR]        (default: build/doc/html)
#
# Sphinx and MyST from Debian 12 (python3-sphinx, python3-myst-parser), MathJax 2 from
# libjs-mathjax copied into OUTDIR/_static/mathjax: the pages need no network.  The
# configuration is doc/_sphinx/conf.py.  Warnings are errors (-W --keep-going -n): a broken
# cross-reference, a page outside the toctree or a block that does not parse fails the build.
# Open OUTDIR/index.html in a browser; tools/check-manual.py tests every page in Chromium.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$top/build/doc/html}
# Debian's Python: the one that has python3-sphinx (a pyenv or venv python3 may not)
py=${TRIBO_SPH_DOC_PYTHON:-/usr/bin/python3}

if ! "$py" -c 'import sphinx, myst_parser' 2>/dev/null; then
  echo "build-doc: Sphinx or MyST is missing for $py; install the Debian packages" \
       "python3-sphinx python3-myst-parser libjs-mathjax (tools/setup.sh does, as root)" >&2
  exit 1
fi
# a fresh build: an earlier build here is removed first (a page gone from doc/ leaves no
# stale HTML behind); a non-empty directory that is no Sphinx output is left alone
if [ -d "$out" ] && [ -n "$(ls -A "$out")" ]; then
  if [ -f "$out/.buildinfo" ]; then
    rm -rf "$out"
  else
    echo "build-doc: $out is not empty and holds no Sphinx build (.buildinfo); not writing there" >&2
    exit 1
  fi
fi
mkdir -p "$out"
out=$(cd "$out" && pwd)
# the doctrees (Sphinx's cache) beside the output, not inside it
doctrees=$(dirname "$out")/.doctrees-$(basename "$out")
start=$(date +%s)
# -E: read every page again, so that what a page's links resolve to is never stale
"$py" -m sphinx -b html -E -W --keep-going -n -q -j 1 \
      -c "$top/doc/_sphinx" -d "$doctrees" "$top/doc" "$out"
echo "build-doc: $(find "$out" -name '*.html' | wc -l) HTML pages in $out" \
     "($(( $(date +%s) - start )) s); open $out/index.html"
