# Sphinx configuration of the TRIBO-SPH manual (HTML).
#
# Build it with tools/build-doc.sh [OUTDIR], which runs
#   sphinx-build -b html -c doc/_sphinx -W --keep-going -n doc OUTDIR
# with Debian 12's python3-sphinx and python3-myst-parser.
#
# This file lives in doc/_sphinx/ and not in doc/ for the same reason LAMMPS keeps its own
# in doc/utils/sphinx-config/ and not in doc/src/: doc/ holds only the pages, which are
# copied as they are into doc/src of a LAMMPS source tree to build them with the LAMMPS
# manual.  Everything that the stand-alone build needs beyond the pages (this file, the
# extension tribo_lammps.py with the LAMMPS lexer, the links to the LAMMPS manual and the
# offline MathJax) is here.
import os
import re
import sys

_here = os.path.dirname(os.path.abspath(__file__))
_top = os.path.abspath(os.path.join(_here, '..', '..'))
sys.path.insert(0, _here)


def _version():
    """The plugin's version, from project(... VERSION x.y ...) of the top CMakeLists.txt."""
    try:
        with open(os.path.join(_top, 'CMakeLists.txt'), encoding='utf-8') as f:
            m = re.search(r'project\s*\(\s*\w+\s+VERSION\s+([0-9][0-9.]*)', f.read())
        return m.group(1) if m else ''
    except OSError:
        return ''


project = 'TRIBO-SPH'
author = 'the TRIBO-SPH developers'
copyright = 'the TRIBO-SPH developers'
version = release = _version()

extensions = [
    'sphinx.ext.mathjax',
    'myst_parser',
    'tribo_lammps',
]

root_doc = 'index'
source_suffix = {'.rst': 'restructuredtext', '.md': 'markdown'}
# doc/README.md describes the directory for someone browsing the repository; the manual's
# front page is index.rst
exclude_patterns = ['_sphinx', 'README.md']

# as in the LAMMPS manual: blocks without a language are not highlighted
highlight_language = 'none'
pygments_style = 'default'

# MyST (the Markdown pages results.md and performance.md): GitHub-style anchors on headings
# down to ###, so that [text](page.md#a-heading) links resolve
myst_heading_anchors = 3

# -- HTML -----------------------------------------------------------------------------------
html_theme = 'alabaster'
html_title = 'TRIBO-SPH manual'
html_theme_options = {
    'description': 'SPH friction and friction heat for LAMMPS',
    'fixed_sidebar': False,
    'page_width': '1180px',
    'sidebar_width': '250px',
    'show_relbars': True,
}
html_sidebars = {'**': ['about.html', 'navigation.html', 'relations.html', 'searchbox.html']}
html_show_sourcelink = False
# no summaries under the search results: Sphinx makes them from the text of each page found,
# where the math is TeX source (\(du/dt\)) that no MathJax typesets, and it fetches the pages
# for them, which a browser refuses for file:// URLs (a manual opened from disk)
html_show_search_summary = False
html_permalinks = True

# MathJax 2 from Debian's libjs-mathjax, copied into _static/mathjax of the output by
# tribo_lammps (tribo_mathjax_dir), so the pages need no network.  CommonHTML output with the
# TeX fonts; the renderer menu is hidden since only that output jax is copied.
tribo_mathjax_dir = os.environ.get('TRIBO_SPH_MATHJAX_DIR', '/usr/share/javascript/mathjax')
mathjax_path = 'mathjax/MathJax.js?config=TeX-AMS_CHTML'
mathjax2_config = {
    'tex2jax': {
        'inlineMath': [['\\(', '\\)']],
        'displayMath': [['\\[', '\\]']],
        'processEscapes': False,
    },
    # a TeX error shows as an error node (merror), not as the TeX source (noErrors) or a red
    # macro name (noUndefined), so that tools/check-manual.py can find it
    'TeX': {'noErrors': {'disabled': True}, 'noUndefined': {'disabled': True}},
    'MathMenu': {'showRenderer': False, 'showFontMenu': False},
    'CommonHTML': {'linebreaks': {'automatic': False}},
    'messageStyle': 'none',
}

# :doc: links to pages that are not in doc/ go to the LAMMPS manual, which is where they
# resolve when the pages are built as part of it (doc/src of LAMMPS)
tribo_lammps_manual = 'https://docs.lammps.org/'
