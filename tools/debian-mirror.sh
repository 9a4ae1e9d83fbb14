#!/usr/bin/env bash
# Prints the Debian archive that tools/build-lammps.sh fetches LAMMPS's source package from:
# TRIBO_SPH_DEBIAN_MIRROR if set, else the Debian archives that the system's apt sources name
# (one-line entries in sources.list and sources.list.d/*.list, deb822 stanzas in
# sources.list.d/*.sources, read in apt's order), so that a local mirror or an apt proxy
# works as it does for apt.  A Debian archive here: a deb or deb-src entry, enabled, with the
# component main and a suite of a Debian release (not -security).  Other vendors name their
# suites so too (stable main), so the candidates come ranked: signed by Debian's archive
# keyring first, then those without Signed-By, then the others; build-lammps.sh takes the
# first that lists the source package.  Exits 1, saying so, where there is none.
#
#   tools/debian-mirror.sh [--all] [APT_DIR]     (APT_DIR: default /etc/apt; the tests pass
#                                                 their own; --all: every candidate, ranked)
set -euo pipefail
all=0
if [ "${1:-}" = --all ]; then all=1; shift; fi
dir=${1:-/etc/apt}
if [ -n "${TRIBO_SPH_DEBIAN_MIRROR:-}" ]; then echo "${TRIBO_SPH_DEBIAN_MIRROR%/}"; exit 0; fi

codename='^(buzz|rex|bo|hamm|slink|potato|woody|sarge|etch|lenny|squeeze|wheezy|jessie|stretch|buster|bullseye|bookworm|trixie|forky|duke|sid|oldoldstable|oldstable|stable|testing|unstable|experimental)(-updates|-backports|-proposed-updates)?$'

# rank URI: 0 signed by debian-archive-keyring, 1 no Signed-By, 2 another key
one_line() {
  awk -v re="$codename" '
    { sub(/#.*/, "") }
    $1 == "deb" || $1 == "deb-src" {
      i = 2; opts = ""
      if ($2 ~ /^\[/) { while (i <= NF) { opts = opts " " $i; if ($i ~ /\]$/) break; i++ } i++ }
      uri = $i; suite = $(i + 1); main = 0
      for (k = i + 2; k <= NF; k++) if ($k == "main") main = 1
      if (!main || suite !~ re || opts ~ /enabled=no/) next
      rank = (opts ~ /debian-archive-keyring/) ? 0 : (opts ~ /signed-by=/) ? 2 : 1
      print rank, uri
    }' "$1"
}
deb822() {
  awk -v re="$codename" '
    function flush(   n, s, k, ok, c, rank) {
      if (types ~ /(^| )deb(-src)?( |$)/ && enabled != "no" && comps ~ /(^| )main( |$)/ && uris != "") {
        n = split(suites, s, " "); ok = 0
        for (k = 1; k <= n; k++) if (s[k] ~ re) ok = 1
        if (ok) {
          rank = (signed ~ /debian-archive-keyring/) ? 0 : (signed != "") ? 2 : 1
          split(uris, c, " "); print rank, c[1]
        }
      }
      types = uris = suites = comps = enabled = signed = ""
    }
    /^[ \t]*#/ { next }
    { sub(/#.*/, "") }
    /^[ \t]*$/ { flush(); next }
    /^[A-Za-z-]+:/ {
      key = tolower($1); sub(/:$/, "", key); val = $0; sub(/^[^:]*:[ \t]*/, "", val)
      if (key == "types") types = val; else if (key == "uris") uris = val
      else if (key == "suites") suites = val; else if (key == "components") comps = val
      else if (key == "enabled") enabled = tolower(val); else if (key == "signed-by") signed = val " "
      next
    }
    /^[ \t]/ { if (key == "uris") uris = uris " " $1; else if (key == "suites") suites = suites " " $0
               else if (key == "signed-by") signed = signed $0 }
    END { flush() }' "$1"
}

candidates() {
  local f
  [ -f "$dir/sources.list" ] && one_line "$dir/sources.list"
  # sources.list.d in apt's order: by file name, .list and .sources alike
  for f in $(ls "$dir/sources.list.d" 2>/dev/null | LC_ALL=C sort); do
    case "$f" in
      *.list) one_line "$dir/sources.list.d/$f" ;;
      *.sources) deb822 "$dir/sources.list.d/$f" ;;
    esac
  done
  return 0
}

# ranked, in apt's order within a rank, each URI once, without a trailing slash
ranked=$(candidates | awk '{sub(/\/$/, "", $2); print NR, $1, $2}' | sort -k2,2n -k1,1n |
         awk '!seen[$3]++ {print $3}')
if [ -z "$ranked" ]; then
  echo "debian-mirror: no Debian archive in the apt sources ($dir/sources.list, $dir/sources.list.d/*.list and *.sources); name one with TRIBO_SPH_DEBIAN_MIRROR=<URI of a Debian archive>" >&2
  exit 1
fi
if [ $all = 1 ]; then echo "$ranked"; else echo "${ranked%%$'\n'*}"; fi
