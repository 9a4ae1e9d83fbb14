#!/usr/bin/python3
"""Open every page of a built HTML manual in headless Chromium and check it.

    tools/check-manual.py [--mode http|file|both] [--chromium PATH] HTMLDIR
    tools/check-manual.py --self-test

Each page (every *.html of HTMLDIR outside _static/, _images/, _downloads/ and _sources/) is
loaded in one headless Chromium (Debian's chromium), and the page fails where:

* console: the console shows an error (console.error, an uncaught exception, a resource that
  did not load: Chromium's own log entries of level error);
* network: the page asked for anything outside the manual (the manual must work offline); such
  requests are refused before they leave the browser;
* image: an <img> was not decoded (naturalWidth 0: a missing or broken file);
* link, anchor: an internal link (<a href>) points to a file that is not in HTMLDIR, or to a
  #fragment that no element of the target page has (id, or name of an <a>);
* math: MathJax did not typeset the page: an element of class "math" (Sphinx's output for
  :math: and .. math::) without MathJax output inside, TeX delimiters \\( \\) \\[ \\] or $$ left
  in the text, or MathJax error nodes (merror, "Math Processing Error");
* search: search.html?q=friction lists no page (and the links it lists are checked too).

Chromium runs with the MathJax fonts of Debian's fonts-mathjax hidden (fontconfig), so MathJax
loads the web fonts copied into the manual, as for a reader without that package, and a
missing font file shows as a console error.

--mode http (the default) serves HTMLDIR on 127.0.0.1 from this process, as a web server would;
file opens the files as file:// URLs, as a reader who opens index.html does; both does both.

--self-test writes a small synthetic HTML tree, with a good page and pages with one defect each
(a missing image, an image that does not decode, a broken link, a broken anchor, a console
error, raw TeX, a TeX error, a request for the network), and checks that the good pages pass and
that each defect is reported: the checker can fail.

Chromium is driven through its DevTools protocol over a pipe (--remote-debugging-pipe: JSON
messages separated by NUL bytes on file descriptors 3 and 4), so no websocket client and no
package beyond Python's standard library and Debian's chromium is needed.  Exit status 0 when
every page passes, 1 when one fails, 2 on a usage or set-up error.
"""
import argparse
import base64
import functools
import html.parser
import http.server
import json
import os
import queue
import shutil
import struct
import subprocess
import sys
import tempfile
import threading
import time
import urllib.parse
import zlib

SKIP_DIRS = ('_static', '_images', '_downloads', '_sources')
PAGE_TIMEOUT = 90.0  # seconds for one page: load, typesetting, checks
# the events that show the page is still loading or reporting
QUIET_BREAKERS = ('Fetch.', 'Log.', 'Runtime.consoleAPICalled', 'Runtime.exceptionThrown',
                  'Network.requestWillBeSent', 'Network.responseReceived',
                  'Network.loadingFailed', 'Network.loadingFinished')
DEBUG = os.environ.get('CHECK_MANUAL_DEBUG') == '1'

CHROMIUM_FLAGS = [
    '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--no-default-browser-check', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--disable-extensions',
    '--disable-default-apps', '--disable-dev-shm-usage', '--mute-audio',
    '--disable-features=Translate,MediaRouter,OptimizationHints',
    '--remote-debugging-pipe', '--window-size=1280,1024',
]


FONTS_CONF = '''<?xml version="1.0"?>
<!DOCTYPE fontconfig SYSTEM "fonts.dtd">
<fontconfig>
  <include ignore_missing="yes">/etc/fonts/fonts.conf</include>
  <selectfont><rejectfont>
    <glob>/usr/share/fonts/*/mathjax/*</glob>
  </rejectfont></selectfont>
</fontconfig>
'''


class CheckError(Exception):
    pass


# --- the DevTools protocol over a pipe ------------------------------------------------------

class Browser:
    """One headless Chromium; send() a command and wait for its answer, events() drains the
    events that arrived."""

    def __init__(self, chromium, workdir):
        self.profile = tempfile.mkdtemp(prefix='profile-', dir=workdir)
        self.log_path = os.path.join(workdir, 'chromium.log')
        to_chrome_r, self._to_chrome_w = os.pipe()
        self._from_chrome_r, from_chrome_w = os.pipe()

        def child_fds():  # Chromium reads commands on fd 3 and writes answers on fd 4
            a, b = os.dup(to_chrome_r), os.dup(from_chrome_w)
            os.dup2(a, 3)
            os.dup2(b, 4)

        self._log = open(self.log_path, 'wb')
        # the MathJax fonts that Debian's fonts-mathjax installs system-wide are hidden from
        # Chromium: MathJax then loads its web fonts from the manual, as it does for a reader
        # without that package, so that a missing font file shows as an error
        fonts_conf = os.path.join(workdir, 'fonts.conf')
        with open(fonts_conf, 'w') as f:
            f.write(FONTS_CONF)
        env = dict(os.environ, FONTCONFIG_FILE=fonts_conf)
        cmd = [chromium] + CHROMIUM_FLAGS + ['--user-data-dir=' + self.profile, 'about:blank']
        try:
            self.proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=self._log,
                                         stderr=subprocess.STDOUT, pass_fds=(3, 4), env=env,
                                         preexec_fn=child_fds)
        except OSError as e:
            raise CheckError('cannot start %s: %s (install Debian\'s chromium: tools/setup.sh)'
                             % (chromium, e))
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self._next_id = 0
        self._answers = {}
        self._cond = threading.Condition()
        self._write_lock = threading.Lock()
        self._events = queue.Queue()
        self._closed = False
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self):
        buf = b''
        while True:
            try:
                chunk = os.read(self._from_chrome_r, 1 << 16)
            except OSError:
                chunk = b''
            if not chunk:
                with self._cond:
                    self._closed = True
                    self._cond.notify_all()
                return
            buf += chunk
            while b'\0' in buf:
                raw, buf = buf.split(b'\0', 1)
                msg = json.loads(raw.decode('utf-8'))
                if 'id' in msg:
                    with self._cond:
                        self._answers[msg['id']] = msg
                        self._cond.notify_all()
                else:
                    self._events.put(msg)

    def send(self, method, params=None, session=None, timeout=30.0):
        with self._cond:
            self._next_id += 1
            mid = self._next_id
        msg = {'id': mid, 'method': method, 'params': params or {}}
        if DEBUG:
            print('%.3f send %d %s' % (time.monotonic(), mid, method), file=sys.stderr)
        if session:
            msg['sessionId'] = session
        data = json.dumps(msg).encode('utf-8') + b'\0'
        try:
            with self._write_lock:
                while data:
                    data = data[os.write(self._to_chrome_w, data):]
        except OSError as e:
            raise CheckError('Chromium is gone (%s); see %s' % (e, self.log_path))
        deadline = time.monotonic() + timeout
        with self._cond:
            while mid not in self._answers:
                left = deadline - time.monotonic()
                if self._closed:
                    raise CheckError('Chromium closed the pipe; see %s' % self.log_path)
                if left <= 0:
                    raise CheckError('no answer to %s within %.0f s' % (method, timeout))
                self._cond.wait(left)
            answer = self._answers.pop(mid)
        if 'error' in answer:
            raise CheckError('%s: %s' % (method, answer['error'].get('message')))
        return answer.get('result', {})

    def next_event(self, timeout):
        try:
            return self._events.get(timeout=max(timeout, 0.0))
        except queue.Empty:
            return None

    def close(self):
        try:
            self.send('Browser.close', timeout=10)
        except CheckError:
            pass
        try:
            self.proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            self.proc.terminate()  # the Chromium this object started, by its pid
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        for fd in (self._to_chrome_w, self._from_chrome_r):
            try:
                os.close(fd)
            except OSError:
                pass
        self._log.close()
        shutil.rmtree(self.profile, ignore_errors=True)


# --- what runs in the page -------------------------------------------------------------------

# resolves when MathJax (2, or 3) has typeset the page, or at once on a page without it
WAIT_FOR_MATH = r"""
new Promise(function (resolve) {
  var t0 = Date.now();
  function poll() {
    var mj = window.MathJax;
    if (mj && mj.Hub && mj.Hub.Register) {            // MathJax 2
      mj.Hub.Register.StartupHook('End', function () {
        mj.Hub.Queue(function () { resolve('mathjax2'); });
      });
    } else if (mj && mj.startup && mj.startup.promise) { // MathJax 3
      mj.startup.promise.then(function () { resolve('mathjax3'); },
                              function (e) { resolve('mathjax3 failed: ' + e); });
    } else if (Date.now() - t0 < 3000 &&
               document.querySelector('script[src*="MathJax.js"], script[src*="tex-"]')) {
      setTimeout(poll, 50);                            // loaded but not yet run
    } else {
      resolve('none');
    }
  }
  poll();
})
"""

# the number of pages that Sphinx's search page lists, once it has searched (20 s at most)
SEARCH_HITS = r"""
new Promise(function (resolve) {
  var t0 = Date.now();
  (function poll() {
    // the summary says "Search finished, found N page(s) ..." when the list is complete
    var n = document.querySelectorAll('#search-results li').length;
    var summary = document.querySelector('#search-results p.search-summary');
    var m = summary ? /(\d+)/.exec(summary.textContent) : null;
    if ((m && n >= Number(m[1])) || Date.now() - t0 > 20000) resolve(n);
    else setTimeout(poll, 100);
  })();
})
"""

COLLECT = r"""
(async function () {
  var out = {images: [], links: [], ids: [], math: {}};
  for (var img of Array.from(document.images)) {
    if (!img.complete || img.naturalWidth === 0) {
      try { await img.decode(); } catch (e) {}
    }
    out.images.push({src: img.currentSrc || img.src || img.getAttribute('src') || '',
                     ok: img.complete && img.naturalWidth > 0, width: img.naturalWidth});
  }
  for (var a of Array.from(document.querySelectorAll('a[href]'))) {
    var u;
    try { u = new URL(a.getAttribute('href'), document.baseURI); } catch (e) {
      out.links.push({href: a.getAttribute('href'), bad: true}); continue;
    }
    var frag = u.hash ? u.hash.slice(1) : '';
    try { frag = decodeURIComponent(frag); } catch (e) {}
    out.links.push({href: a.getAttribute('href'), url: u.href, protocol: u.protocol,
                    origin: u.origin, path: u.pathname, fragment: frag});
  }
  for (var el of Array.from(document.querySelectorAll('[id]'))) out.ids.push(el.id);
  for (var el of Array.from(document.querySelectorAll('a[name]'))) out.ids.push(el.getAttribute('name'));
  // math: Sphinx writes :math: as span.math and .. math:: as div.math
  var mathEls = Array.from(document.querySelectorAll('.math'));
  var OUTPUT = '.MathJax_CHTML, .MathJax, .MathJax_SVG, .MathJax_MathML, mjx-container';
  var untypeset = mathEls.filter(function (e) { return !e.querySelector(OUTPUT); });
  var errors = Array.from(document.querySelectorAll(
      '.MathJax_Error, merror, .mjx-merror, [data-mjx-error], .mjx-noError'));
  var jaxErrors = [];
  if (window.MathJax && MathJax.Hub && MathJax.Hub.getAllJax) {
    for (var jax of MathJax.Hub.getAllJax()) {
      var mml = '';
      try { mml = jax.root.toMathML(''); } catch (e) { mml = '<merror>' + e + '</merror>'; }
      if (mml.indexOf('<merror') >= 0) jaxErrors.push(jax.originalText);
    }
  }
  // the text a reader sees, without code and without the TeX sources MathJax keeps
  var clone = document.body.cloneNode(true);
  for (var e of Array.from(clone.querySelectorAll(
      'pre, code, kbd, samp, script, style, textarea, .highlight, .MJX_Assistive_MathML')))
    e.remove();
  var text = clone.textContent;
  var raw = [];
  for (var d of ['\\(', '\\)', '\\[', '\\]', '$$']) {
    var i = text.indexOf(d);
    if (i >= 0) raw.push(d + ' in "' + text.slice(Math.max(0, i - 30), i + 40).replace(/\s+/g, ' ') + '"');
  }
  out.math = {elements: mathEls.length, untypeset: untypeset.length,
              untypesetSample: untypeset.slice(0, 3).map(function (e) { return e.textContent.slice(0, 80); }),
              errorNodes: errors.length,
              errorSample: errors.slice(0, 3).map(function (e) { return e.textContent.slice(0, 80); }),
              jaxErrors: jaxErrors.slice(0, 5), jaxErrorCount: jaxErrors.length,
              raw: raw, processingError: text.indexOf('Math Processing Error') >= 0,
              typesetter: window.MathJax ? (MathJax.version || 'MathJax') : null};
  out.title = document.title;
  return out;
})()
"""


# --- serving the tree -------------------------------------------------------------------------

class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    misses = None

    def log_message(self, fmt, *args):
        pass

    def send_error(self, code, message=None, explain=None):
        if self.misses is not None:
            self.misses.append('%d %s' % (code, self.path))
        super().send_error(code, message, explain)

    def end_headers(self):
        self.send_header('Cache-Control', 'no-store')
        super().end_headers()


def serve(root):
    misses = []
    handler = type('Handler', (_QuietHandler,), {'misses': misses})
    httpd = http.server.ThreadingHTTPServer(('127.0.0.1', 0),
                                            functools.partial(handler, directory=root))
    httpd.daemon_threads = True
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    return httpd, 'http://127.0.0.1:%d/' % httpd.server_address[1], misses


# --- the checks -------------------------------------------------------------------------------

class _IdParser(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids = set()

    def handle_starttag(self, tag, attrs):
        for k, v in attrs:
            if k == 'id' or (tag == 'a' and k == 'name'):
                self.ids.add(v)


def static_ids(path):
    p = _IdParser()
    with open(path, encoding='utf-8', errors='replace') as f:
        p.feed(f.read())
    return p.ids


def find_pages(root):
    pages = []
    for d, dirs, files in os.walk(root):
        rel = os.path.relpath(d, root)
        if rel != '.' and rel.split(os.sep)[0] in SKIP_DIRS:
            dirs[:] = []
            continue
        dirs.sort()
        pages += [os.path.relpath(os.path.join(d, f), root) for f in sorted(files)
                  if f.endswith('.html')]
    return pages


class Checker:
    def __init__(self, browser, root, mode, screenshots=None):
        self.b = browser
        self.screenshots = screenshots
        self.search_query = 'friction'
        self.root = os.path.abspath(root)
        self.mode = mode
        self.httpd = None
        self.misses = []
        if mode == 'http':
            self.httpd, self.base, self.misses = serve(self.root)
        else:
            self.base = 'file://' + urllib.parse.quote(self.root) + '/'
        self.base_origin = urllib.parse.urlsplit(self.base)
        target = self.b.send('Target.createTarget', {'url': 'about:blank'})['targetId']
        self.session = self.b.send('Target.attachToTarget',
                                   {'targetId': target, 'flatten': True})['sessionId']
        for domain in ('Page', 'Runtime', 'Log', 'Network'):
            self.send(domain + '.enable')
        self.send('Page.setLifecycleEventsEnabled', {'enabled': True})
        self.send('Network.setCacheDisabled', {'cacheDisabled': True})
        self.loaded = set()  # the loaderIds of the documents whose load event came
        # every request stops here first: the manual's own go on, the others are refused
        self.send('Fetch.enable', {'patterns': [{'urlPattern': '*'}]})

    def close(self):
        if self.httpd:
            self.httpd.shutdown()
            self.httpd.server_close()

    def send(self, method, params=None, timeout=30.0):
        return self.b.send(method, params, session=self.session, timeout=timeout)

    def url_of(self, page):
        return self.base + urllib.parse.quote(page.replace(os.sep, '/'))

    def local(self, url):
        """The file of HTMLDIR that a URL names, or None for a URL outside the manual."""
        u = urllib.parse.urlsplit(url)
        if self.mode == 'http':
            if (u.scheme, u.netloc) != (self.base_origin.scheme, self.base_origin.netloc):
                return None
            rel = urllib.parse.unquote(u.path).lstrip('/')
            path = os.path.normpath(os.path.join(self.root, rel))
        else:
            if u.scheme != 'file':
                return None
            path = os.path.normpath(urllib.parse.unquote(u.path))
        if u.path.endswith('/'):
            path = os.path.join(path, 'index.html')
        if os.path.commonpath([self.root, path]) != self.root:
            return ''  # on this machine but outside the manual: counts as missing
        return path

    def _handle(self, ev, errors):
        method, p = ev.get('method'), ev.get('params', {})
        if DEBUG:
            print('%.3f event %s %s' % (time.monotonic(), method, json.dumps(p)[:150]), file=sys.stderr)
        if ev.get('sessionId') != self.session:
            return
        if method == 'Fetch.requestPaused':
            url = p['request']['url']
            if url == self.base + 'favicon.ico' and \
                    not os.path.isfile(os.path.join(self.root, 'favicon.ico')):
                # the browser's own request for an icon that no page asked for
                self.send('Fetch.fulfillRequest', {'requestId': p['requestId'],
                                                   'responseCode': 204})
            elif self.local(url) is not None or url.startswith(('data:', 'blob:', 'about:')):
                self.send('Fetch.continueRequest', {'requestId': p['requestId']})
            else:
                errors.append(('network', 'request for %s refused (the manual must work '
                                          'without a network)' % url))
                self.send('Fetch.failRequest', {'requestId': p['requestId'],
                                                'errorReason': 'BlockedByClient'})
        elif method == 'Runtime.consoleAPICalled' and p.get('type') in ('error', 'assert'):
            args = ' '.join(str(a.get('value', a.get('description', ''))) for a in p.get('args', []))
            errors.append(('console', 'console.%s: %s' % (p['type'], args[:300])))
        elif method == 'Runtime.exceptionThrown':
            d = p.get('exceptionDetails', {})
            desc = d.get('exception', {}).get('description') or d.get('text', '')
            errors.append(('console', 'uncaught exception: %s (%s:%s)' % (
                desc.splitlines()[0][:300] if desc else '?', d.get('url', ''), d.get('lineNumber'))))
        elif method == 'Log.entryAdded' and p.get('entry', {}).get('level') == 'error':
            e = p['entry']
            if 'refused (the manual must work' in e.get('text', ''):
                return
            if e.get('source') == 'network' and 'ERR_BLOCKED_BY_CLIENT' in e.get('text', ''):
                return  # a request we refused: reported as such
            errors.append(('console', '%s: %s %s' % (e.get('source'), e.get('text', '')[:300],
                                                     e.get('url', ''))))
        elif method == 'Network.loadingFailed':
            if not p.get('canceled') and p.get('blockedReason') is None and \
                    p.get('errorText') != 'net::ERR_BLOCKED_BY_CLIENT':
                errors.append(('console', 'loading failed: %s (%s)' % (
                    p.get('errorText'), p.get('type'))))
        elif method == 'Network.responseReceived':
            status = p.get('response', {}).get('status', 200)
            if status >= 400:
                errors.append(('console', 'HTTP %d for %s' % (status, p['response'].get('url'))))
        elif method == 'Page.lifecycleEvent' and p.get('name') == 'load':
            self.loaded.add(p.get('loaderId'))

    def _pump(self, errors, until, deadline):
        """Handle events until until() is true; False at the deadline."""
        while not until():
            left = deadline - time.monotonic()
            if left <= 0:
                return until()
            ev = self.b.next_event(min(left, 0.02))  # short: until() may turn true meanwhile
            if ev is not None:
                self._handle(ev, errors)
        return True

    def _evaluate(self, expr, errors, timeout):
        """Runtime.evaluate while the events go on being handled (a page that loads files
        while it runs the expression needs its requests continued)."""
        result = {}

        def run():
            try:
                result['r'] = self.send('Runtime.evaluate', {
                    'expression': expr, 'awaitPromise': True, 'returnByValue': True},
                    timeout=timeout)
            except CheckError as e:
                result['e'] = e
        t = threading.Thread(target=run, daemon=True)
        t.start()
        self._pump(errors, lambda: not t.is_alive(), time.monotonic() + timeout + 5)
        t.join(1)
        if 'e' in result:
            raise result['e']
        r = result.get('r', {})
        if 'exceptionDetails' in r:
            raise CheckError('evaluation failed: %s' % r['exceptionDetails'].get('text'))
        return r.get('result', {}).get('value')

    def check_page(self, page, query=''):
        errors = []
        deadline = time.monotonic() + PAGE_TIMEOUT
        # what is left of the page before: its requests are continued, its errors dropped
        self._pump([], lambda: False, time.monotonic() + 0.05)
        url = self.url_of(page) + query
        nav = {}

        def navigate():
            try:
                nav['r'] = self.send('Page.navigate', {'url': url}, timeout=PAGE_TIMEOUT)
            except CheckError as e:
                nav['e'] = e
        t = threading.Thread(target=navigate, daemon=True)
        t.start()
        self._pump(errors, lambda: not t.is_alive(), deadline)
        t.join(1)
        if 'e' in nav or 'r' not in nav or nav['r'].get('errorText'):
            errors.append(('load', 'cannot load %s: %s' % (
                url, nav.get('e') or nav.get('r', {}).get('errorText', 'no answer'))))
            return errors, None
        loader = nav['r'].get('loaderId')
        if not self._pump(errors, lambda: loader in self.loaded, deadline):
            errors.append(('load', 'no load event within %.0f s' % PAGE_TIMEOUT))
            return errors, None
        how = self._evaluate(WAIT_FOR_MATH, errors, max(deadline - time.monotonic(), 1))
        hits = None
        if query:  # the search page: its results first, so that their links are checked too
            hits = self._evaluate(SEARCH_HITS, errors, max(deadline - time.monotonic(), 1))
        info = self._evaluate(COLLECT, errors, max(deadline - time.monotonic(), 1))
        # late requests (fonts) and their errors: until 0.5 s pass without a request, a
        # console message or a log entry (10 s at most)
        now = last = time.monotonic()
        end = min(deadline, now + 10)
        while now < end and now - last < 0.5:
            ev = self.b.next_event(0.05)
            now = time.monotonic()
            if ev is not None:
                self._handle(ev, errors)
                if ev.get('method', '').startswith(QUIET_BREAKERS):
                    last = now
        errors = list(dict.fromkeys(errors))  # a file asked for twice: one message
        if query:
            info['search_hits'] = hits
            if not hits:
                errors.append(('search', 'searching %s finds no page' % query))
        if self.screenshots:
            shot = self.send('Page.captureScreenshot', {'format': 'png'})['data']
            name = '%s-%s%s.png' % (self.mode, page.replace(os.sep, '_')[:-len('.html')],
                                    '-query' if query else '')
            with open(os.path.join(self.screenshots, name), 'wb') as f:
                f.write(base64.b64decode(shot))
        info['typeset_by'] = how
        m = info['math']
        for img in info['images']:
            if not img['ok']:
                errors.append(('image', 'image not decoded (naturalWidth 0): %s' % img['src']))
        if m['untypeset']:
            errors.append(('math', '%d of %d math elements have no MathJax output (%s); e.g. %s'
                           % (m['untypeset'], m['elements'], how, m['untypesetSample'])))
        if m['errorNodes'] or m['jaxErrorCount'] or m['processingError']:
            errors.append(('math', 'MathJax errors: %d error nodes %s, %d formulas with merror %s%s'
                           % (m['errorNodes'], m['errorSample'], m['jaxErrorCount'],
                              m['jaxErrors'], ', "Math Processing Error"'
                              if m['processingError'] else '')))
        for r in m['raw']:
            errors.append(('math', 'TeX left untypeset: %s' % r))
        return errors, info

    def check(self, pages=None, out=sys.stdout):
        pages = pages if pages is not None else find_pages(self.root)
        results, ids = {}, {}
        for page in pages:
            t0 = time.monotonic()
            errs, info = self.check_page(page)
            results[page] = [errs, info, time.monotonic() - t0]
            if info:
                ids[os.path.join(self.root, page)] = set(info['ids'])
        if self.search_query and 'search.html' in pages:
            # the search page with a query: its index loads and it lists pages
            errs, info = self.check_page('search.html', '?q=' + self.search_query)
            results['search.html?q=' + self.search_query] = [errs, info, 0.0]
        n_links = n_external = 0
        hosts = set()
        for page, (errs, info, _) in results.items():
            if not info:
                continue
            for link in info['links']:
                if link.get('bad'):
                    errs.append(('link', 'link that is no URL: %r' % link['href']))
                    continue
                if link['protocol'] in ('mailto:', 'javascript:', 'data:'):
                    continue
                path = self.local(link['url'])
                if path is None:
                    n_external += 1
                    hosts.add(link['origin'])
                    continue
                n_links += 1
                if not path or not os.path.isfile(path):
                    errs.append(('link', 'link to a missing file: %s' % link['href']))
                    continue
                frag = link['fragment']
                if not frag:
                    continue
                if not path.endswith('.html'):
                    errs.append(('anchor', 'anchor #%s in a file that is no page: %s'
                                 % (frag, link['href'])))
                    continue
                if path not in ids:
                    ids[path] = static_ids(path)
                if frag not in ids[path]:
                    errs.append(('anchor', 'no element with id "%s" in %s: %s'
                                 % (frag, os.path.relpath(path, self.root), link['href'])))
        if self.misses:
            # files the pages asked the server for that are not there (seen by the server)
            results.setdefault('(server)', [[], None, 0.0])
            for miss in self.misses:
                results['(server)'][0].append(('console', 'served: ' + miss))
        failed = 0
        for page, (errs, info, dt) in results.items():
            errs[:] = list(dict.fromkeys(errs))
            status = 'FAIL' if errs else 'ok'
            failed += bool(errs) and page in pages
            extra = ''
            if info:
                extra = ' (%d images, %d links, %d math, %s, %.1f s)' % (
                    len(info['images']), len(info['links']), info['math']['elements'],
                    info['typeset_by'], dt)
                if 'search_hits' in info:
                    extra = ' (%s pages found)' % info['search_hits']
            print('%-4s [%s] %s%s' % (status, self.mode, page, extra), file=out)
            for kind, msg in errs:
                print('       %s: %s' % (kind, msg), file=out)
        others = sum(bool(r[0]) for p, r in results.items() if p not in pages)
        print('check-manual [%s]: %d pages, %d failed%s; %d internal links checked, %d external '
              'links not followed (%s)' % (self.mode, len(pages), failed,
                                           ' (and %d other checks)' % others if others else '',
                                           n_links, n_external,
                                           ', '.join(sorted(hosts)) or 'none'), file=out)
        return results


def run_checks(root, modes, chromium, pages=None, out=sys.stdout, screenshots=None):
    workdir = tempfile.mkdtemp(prefix='check-manual-')
    browser = Browser(chromium, workdir)
    all_results = {}
    try:
        for mode in modes:
            checker = Checker(browser, root, mode, screenshots)
            try:
                all_results[mode] = checker.check(pages, out)
            finally:
                checker.close()
    except CheckError:
        print('--- the end of %s:' % browser.log_path, file=sys.stderr)
        browser._log.flush()
        with open(browser.log_path, errors='replace') as f:
            sys.stderr.write(''.join(f.readlines()[-30:]))
        raise
    finally:
        browser.close()
        shutil.rmtree(workdir, ignore_errors=True)
    return all_results


# --- the self-test ----------------------------------------------------------------------------

def _png(width, height):
    raw = b''.join(b'\0' + b'\x80\x40\x20' * width for _ in range(height))

    def chunk(kind, data):
        c = kind + data
        return struct.pack('>I', len(data)) + c + struct.pack('>I', zlib.crc32(c) & 0xffffffff)
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, 8, 2, 0, 0, 0))
            + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))


def _mathjax_head(mathjax_rel):
    # what Sphinx writes for conf.py's mathjax2_config and mathjax_path
    cfg = {'tex2jax': {'inlineMath': [['\\(', '\\)']], 'displayMath': [['\\[', '\\]']]},
           'TeX': {'noErrors': {'disabled': True}, 'noUndefined': {'disabled': True}},
           'messageStyle': 'none'}
    return ('<script type="text/x-mathjax-config">MathJax.Hub.Config(%s)</script>\n'
            '<script async="async" src="%s/MathJax.js?config=TeX-AMS_CHTML"></script>\n'
            % (json.dumps(cfg), mathjax_rel))


def self_test(chromium, mathjax_dir, modes):
    """Write a synthetic tree, check it, and compare what was found with what was planted."""
    tmp = tempfile.mkdtemp(prefix='check-manual-selftest-')
    root = os.path.join(tmp, 'html')
    os.makedirs(os.path.join(root, '_images'))
    os.makedirs(os.path.join(root, 'sub'))
    have_mathjax = os.path.isfile(os.path.join(mathjax_dir, 'MathJax.js'))
    if have_mathjax:
        # the parts of MathJax that doc/_sphinx/tribo_lammps.py copies into the manual
        for part in ('MathJax.js', 'config/TeX-AMS_CHTML.js', 'extensions', 'jax/input/TeX',
                     'jax/element', 'jax/output/CommonHTML', 'fonts/HTML-CSS/TeX/woff',
                     'localization/en'):
            src, dest = os.path.join(mathjax_dir, part), os.path.join(root, '_static', 'mathjax', part)
            if os.path.isdir(src):
                shutil.copytree(src, dest)
            else:
                os.makedirs(os.path.dirname(dest), exist_ok=True)
                shutil.copyfile(src, dest)
    with open(os.path.join(root, '_images', 'good.png'), 'wb') as f:
        f.write(_png(8, 6))
    with open(os.path.join(root, '_images', 'corrupt.png'), 'wb') as f:
        f.write(b'\x89PNG\r\n\x1a\n this is no image')
    with open(os.path.join(root, 'data.txt'), 'w') as f:
        f.write('a download\n')

    def page(name, body, head=''):
        with open(os.path.join(root, name), 'w') as f:
            f.write('<!DOCTYPE html><html><head><meta charset="utf-8"><title>%s</title>'
                    '<link rel="icon" href="data:,">%s</head><body>%s</body></html>'
                    % (name, head, body))
    depth = lambda name: '../' * name.count('/')
    mj = lambda name: _mathjax_head(depth(name) + '_static/mathjax') if have_mathjax else ''
    # the good pages: an image, links to a file, a page, an anchor, a download, a sub-directory
    page('index.html',
         '<h1 id="top">good</h1><img src="_images/good.png" alt="good">'
         '<p>Inline <span class="math notranslate nohighlight">\\(a^2 + b^2 = c^2\\)</span></p>'
         '<div class="math notranslate nohighlight">\\[\\sum_i m_i \\dot u_i = 0\\]</div>'
         '<p><a href="second.html">second</a> <a href="second.html#part-2">part 2</a> '
         '<a href="#top">top</a> <a href="data.txt">data</a> <a href="sub/">sub</a> '
         '<a href="sub/page.html#x%20y">x y</a> <a href="https://docs.lammps.org/fix_nve.html">'
         'fix nve</a> <a href="mailto:nobody@example.org">mail</a></p>'
         '<pre>\\( stays as it is in code $$ </pre>', mj('index.html'))
    page('second.html', '<h2 id="part-2">part 2</h2><a name="old-anchor"></a>'
                        '<a href="index.html#old">x</a>'.replace('#old', '#top'))
    page('sub/index.html', '<p>sub</p><a href="../index.html">up</a>')
    page('sub/page.html', '<p id="x y">x y</p><a href="../second.html#old-anchor">old</a>')
    # one defect each: (page, kind that must be reported, body, head)
    bad = [
        ('bad_missing_image.html', 'image', '<img src="_images/nowhere.png" alt="x">', ''),
        ('bad_corrupt_image.html', 'image', '<img src="_images/corrupt.png" alt="x">', ''),
        ('bad_link.html', 'link', '<a href="no_such_page.html">gone</a>', ''),
        ('bad_link_outside.html', 'link', '<a href="../outside.html">outside</a>', ''),
        ('bad_anchor.html', 'anchor', '<a href="second.html#no-such-section">gone</a>', ''),
        ('bad_anchor_here.html', 'anchor', '<a href="#nowhere">gone</a>', ''),
        ('bad_console.html', 'console', '<script>console.error("planted error")</script>', ''),
        ('bad_exception.html', 'console', '<script>undefinedFunction()</script>', ''),
        ('bad_script.html', 'console', '<p>x</p>', '<script src="_static/missing.js"></script>'),
        ('bad_network.html', 'network', '<img src="https://cdn.example.org/x.png" alt="x">', ''),
        ('bad_raw_math.html', 'math', '<p>raw \\(x^2\\) and $$y$$ left</p>', ''),
        ('bad_untypeset.html', 'math',
         '<span class="math notranslate nohighlight">\\(x\\)</span>', ''),
    ]
    if have_mathjax:
        bad.append(('bad_tex_error.html', 'math',
                    '<span class="math notranslate nohighlight">\\(\\frac{a}\\)</span> '
                    '<span class="math notranslate nohighlight">\\(\\nosuchmacro x\\)</span>',
                    mj('bad_tex_error.html')))
    for name, _, body, head in bad:
        page(name, body, head)
    good = ['index.html', 'second.html', 'sub/index.html', 'sub/page.html']
    ok = True
    print('self-test: each page bad_*.html carries one planted defect and must FAIL; '
          'the other pages must pass')
    try:
        results = run_checks(root, modes, chromium, good + [b[0] for b in bad], out=sys.stdout)
        for mode, res in results.items():
            for name in good:
                if res[name][0]:
                    ok = False
                    print('self-test FAILED [%s]: the good page %s was reported: %s'
                          % (mode, name, res[name][0]))
            for name, kind, _, _ in bad:
                kinds = {k for k, _ in res[name][0]}
                if kind not in kinds:
                    ok = False
                    print('self-test FAILED [%s]: %s: no "%s" error reported (got %s)'
                          % (mode, name, kind, sorted(kinds) or 'none'))
            info = res['index.html'][1]
            if have_mathjax and info and info['math']['elements'] != 2:
                ok = False
                print('self-test FAILED [%s]: index.html: %d math elements found, 2 planted'
                      % (mode, info['math']['elements']))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print('self-test: %s (%d good pages, %d planted defects%s)'
          % ('passed' if ok else 'FAILED', len(good), len(bad),
             '' if have_mathjax else '; no MathJax in %s, math typesetting not tried' % mathjax_dir))
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('htmldir', nargs='?', help='the built manual (tools/build-doc.sh)')
    ap.add_argument('--mode', choices=('http', 'file', 'both'), default='http')
    ap.add_argument('--chromium', default=os.environ.get('CHROMIUM', '/usr/bin/chromium'))
    ap.add_argument('--mathjax', default='/usr/share/javascript/mathjax',
                    help='MathJax 2 for the self-test\'s pages')
    ap.add_argument('--self-test', action='store_true',
                    help='check a synthetic tree with planted defects instead')
    ap.add_argument('--screenshots', metavar='DIR',
                    help='save a screenshot of each page (its top) into DIR')
    ap.add_argument('--min-pages', type=int, default=1,
                    help='fail when HTMLDIR has fewer pages than this')
    args = ap.parse_args()
    modes = ['http', 'file'] if args.mode == 'both' else [args.mode]
    if not (os.path.isfile(args.chromium) and os.access(args.chromium, os.X_OK)):
        print('check-manual: no Chromium at %s: install Debian\'s chromium (tools/setup.sh does)'
              % args.chromium, file=sys.stderr)
        return 2
    try:
        if args.self_test:
            return 0 if self_test(args.chromium, args.mathjax, modes) else 1
        if not args.htmldir or not os.path.isfile(os.path.join(args.htmldir, 'index.html')):
            print('check-manual: no index.html in %s' % args.htmldir, file=sys.stderr)
            return 2
        pages = find_pages(args.htmldir)
        if len(pages) < args.min_pages:
            print('check-manual: %d pages in %s, expected at least %d'
                  % (len(pages), args.htmldir, args.min_pages), file=sys.stderr)
            return 1
        if args.screenshots:
            os.makedirs(args.screenshots, exist_ok=True)
        results = run_checks(args.htmldir, modes, args.chromium, pages,
                             screenshots=args.screenshots)
    except CheckError as e:
        print('check-manual: %s' % e, file=sys.stderr)
        return 2
    failed = sum(bool(r[0]) for res in results.values() for r in res.values())
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
