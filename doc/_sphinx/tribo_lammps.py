"""Sphinx extension: what the LAMMPS manual's own configuration gives our pages.

The pages in doc/ are written for doc/src of a LAMMPS source tree.  Built stand-alone
(tools/build-doc.sh), they need:

* a lexer for ``.. code-block:: LAMMPS`` (Pygments has none; LAMMPS registers its own in
  doc/utils/sphinx-config/LAMMPSLexer.py): ``LAMMPSLexer`` below, written so that it never
  emits an error token, so Sphinx never warns that a block cannot be lexed;
* ``:doc:`` links to stock LAMMPS pages (set, fix_modify, Howto_output, ...), which are not in
  doc/: a ``missing-reference`` handler points them to the LAMMPS manual online
  (``tribo_lammps_manual``, https://docs.lammps.org/<page>.html).  A target whose name
  contains "tribo" is one of ours, so a missing one still warns (and fails the build);
* links of the Markdown pages to files of the repository outside doc/ (an example's input or
  README, a script): they become download links, the file copied into _downloads/ of the
  manual; a link to a directory of the repository (``results/``) is shown as its path;
* MathJax without a network: MathJax 2 of Debian's libjs-mathjax (``tribo_mathjax_dir``) is
  copied into _static/mathjax of the output (the parts the CommonHTML output uses).

``.. index::`` is Sphinx's own directive (LAMMPS uses it as it is: the entries go to
genindex.html), and the other directives of the pages (math, list-table, parsed-literal,
toctree, code-block) are standard too.
"""
import os
import re
import shutil

from docutils import nodes
from pygments.lexer import RegexLexer, bygroups, words
from pygments.token import (Comment, Keyword, Name, Number, Operator, Punctuation, String,
                            Text, Whitespace)
from sphinx import addnodes
from sphinx.errors import ExtensionError
from sphinx.util import logging

logger = logging.getLogger(__name__)

# commands of the LAMMPS input language that our examples use, and the common others
_COMMANDS = (
    'angle_coeff', 'angle_style', 'atom_modify', 'atom_style', 'balance', 'bond_coeff',
    'bond_style', 'boundary', 'change_box', 'clear', 'comm_modify', 'comm_style', 'compute',
    'compute_modify', 'create_atoms', 'create_box', 'delete_atoms', 'dimension',
    'displace_atoms', 'dump', 'dump_modify', 'echo', 'fix', 'fix_modify', 'group', 'if',
    'include', 'info', 'jump', 'label', 'lattice', 'log', 'mass', 'minimize', 'min_modify',
    'min_style', 'molecule', 'neigh_modify', 'neighbor', 'newton', 'next', 'package',
    'pair_coeff', 'pair_modify', 'pair_style', 'pair_write', 'partition', 'plugin', 'print',
    'processors', 'quit', 'read_data', 'read_dump', 'read_restart', 'region', 'replicate',
    'rerun', 'reset_atoms', 'reset_timestep', 'restart', 'run', 'run_style', 'set', 'shell',
    'special_bonds', 'suffix', 'thermo', 'thermo_modify', 'thermo_style', 'timer',
    'timestep', 'uncompute', 'undump', 'unfix', 'units', 'variable', 'velocity',
    'write_coeff', 'write_data', 'write_dump', 'write_restart')


class LAMMPSLexer(RegexLexer):
    """LAMMPS input scripts: commands, comments, strings, variables, numbers.

    Every character matches some rule (the last ones take anything), so the lexer never
    yields an Error token."""
    name = 'LAMMPS'
    aliases = ['lammps']
    filenames = ['in.*']
    tokens = {
        'root': [
            (r'\n', Whitespace),
            (r'[ \t]+', Whitespace),
            (r'#.*?$', Comment.Single),
            (words(_COMMANDS, prefix=r'(?<![^\n])', suffix=r'(?![^\s])'), Keyword),
            (r'"""', String, 'triple'),
            (r'"', String, 'dstring'),
            (r"'", String, 'sstring'),
            (r'\$\{[^}\n]*\}', Name.Variable),
            (r'\$\([^)\n]*\)?', Name.Variable),
            (r'\$[A-Za-z0-9_]', Name.Variable),
            (r'\b([vcfdi]2?_)([A-Za-z0-9_:/-]+)',
             bygroups(Name.Builtin, Name.Variable)),
            (r'[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?(?![A-Za-z_/])', Number),
            (r'&\s*$', Punctuation),
            (r'[-+*/^<>=!&|]', Operator),
            (r'[\[\](),:]', Punctuation),
            (r'[^\s#"\'$\[\](),:&+*/^<>=!|-]+', Name),
            (r'.', Text),
        ],
        'dstring': [
            (r'\$\{[^}\n]*\}|\$[A-Za-z0-9_]', String.Interpol),
            (r'[^"$\n]+', String),
            (r'"', String, '#pop'),
            (r'\n', String, '#pop'),
            (r'.', String),
        ],
        'sstring': [
            (r"[^'\n]+", String),
            (r"'", String, '#pop'),
            (r'\n', String, '#pop'),
        ],
        'triple': [
            (r'"""', String, '#pop'),
            (r'[^"]+', String),
            (r'"', String),
        ],
    }


# page names of the LAMMPS manual: fix_nve, pair_hybrid, Howto_output, Run_options, ...
_LAMMPS_PAGE = re.compile(r'^[A-Za-z][A-Za-z0-9_]*$')


def _lammps_manual_link(app, env, node, contnode):
    """A :doc: target that is none of our pages: the page of the LAMMPS manual."""
    if node.get('refdomain') != 'std' or node.get('reftype') != 'doc':
        return None
    target = node.get('reftarget', '')
    if not _LAMMPS_PAGE.match(target) or 'tribo' in target.lower():
        return None  # one of ours, or not a page name: Sphinx warns as usual
    uri = app.config.tribo_lammps_manual.rstrip('/') + '/' + target + '.html'
    ref = nodes.reference('', '', internal=False, refuri=uri,
                          reftitle='LAMMPS manual: ' + target, classes=['lammps-manual'])
    ref.append(contnode)
    return ref


def _repository_links(app, doctree):
    """Links of the Markdown pages to files of the repository that are no page of the
    manual: a file becomes a download (copied into the manual), a directory its path."""
    env = app.env
    srcdir = os.path.abspath(env.srcdir)
    docdir = os.path.dirname(env.doc2path(env.docname))
    for node in list(doctree.findall(addnodes.pending_xref)):
        if node.get('reftype') != 'myst':
            continue
        path = node.get('reftarget', '').partition('#')[0]
        if not path or '://' in path or path.startswith('mailto:'):
            continue
        full = os.path.normpath(os.path.join(docdir, path))
        if os.path.isfile(full):
            if os.path.commonpath([srcdir, full]) == srcdir and env.path2doc(full) \
                    and env.path2doc(full) in env.found_docs:
                continue  # a page of the manual: MyST resolves it
            dl = addnodes.download_reference(
                '', '', refdoc=env.docname, reftarget=path, reftype='myst', refdomain=None,
                refexplicit=node.get('refexplicit', False), refwarn=False)
            dl.source, dl.line = node.source, node.line
            for child in node.children:
                if isinstance(child, nodes.inline):
                    child['classes'] = ['xref', 'download', 'myst']
                dl.append(child.deepcopy())
            if not node.get('refexplicit', False):
                dl.children = [nodes.literal('', path)]
            node.replace_self(dl)
        elif os.path.isdir(full):
            rel = os.path.relpath(full, os.path.dirname(srcdir))
            text = node.astext() or rel
            lit = nodes.literal('', text, classes=['repository-path'])
            lit['title'] = 'directory ' + rel + '/ of the repository'
            node.replace_self(lit)


# the parts of MathJax 2 that the CommonHTML output of TeX-AMS_CHTML loads
_MATHJAX_PARTS = ('MathJax.js', 'extensions', 'jax/input/TeX', 'jax/element',
                  'jax/output/CommonHTML', 'fonts/HTML-CSS/TeX/woff', 'localization/en')


def _mathjax_config_file(app):
    m = re.search(r'[?&]config=([A-Za-z0-9_.-]+)', app.config.mathjax_path)
    return 'config/%s.js' % m.group(1) if m else None


def _check_mathjax(app):
    if app.builder.format != 'html' or not app.config.tribo_mathjax_dir:
        return
    src = app.config.tribo_mathjax_dir
    if not os.path.isfile(os.path.join(src, 'MathJax.js')):
        raise ExtensionError(
            'MathJax 2 not found in %s (tribo_mathjax_dir): install Debian\'s libjs-mathjax '
            '(tools/setup.sh does) or set TRIBO_SPH_MATHJAX_DIR' % src)


def _copy_mathjax(app, exception):
    if exception is not None or app.builder.format != 'html' or not app.config.tribo_mathjax_dir:
        return
    src = app.config.tribo_mathjax_dir
    dest = os.path.join(app.outdir, '_static', 'mathjax')
    parts = list(_MATHJAX_PARTS)
    config = _mathjax_config_file(app)
    if config:
        parts.append(config)
    for part in parts:
        s, d = os.path.join(src, part), os.path.join(dest, part)
        if os.path.isdir(s):
            shutil.copytree(s, d, dirs_exist_ok=True)
        elif os.path.isfile(s):
            os.makedirs(os.path.dirname(d), exist_ok=True)
            shutil.copyfile(s, d)
        else:
            raise ExtensionError('MathJax: %s is missing' % s)
    logger.info('copied MathJax from %s into %s', src, dest)


def setup(app):
    app.add_lexer('LAMMPS', LAMMPSLexer)
    app.add_config_value('tribo_lammps_manual', 'https://docs.lammps.org/', 'env')
    app.add_config_value('tribo_mathjax_dir', '/usr/share/javascript/mathjax', 'html')
    app.connect('missing-reference', _lammps_manual_link)
    # before Sphinx's DownloadFileCollector (priority 500) collects the download links
    app.connect('doctree-read', _repository_links, priority=400)
    app.connect('builder-inited', _check_mathjax)
    app.connect('build-finished', _copy_mathjax)
    return {'version': '1', 'parallel_read_safe': True, 'parallel_write_safe': True}
