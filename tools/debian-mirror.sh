#!/usr/bin/env bash
# Prints the Debian archive that tools/build-lammps.sh fetches LAMMPS's source package from:
# TRIBO_SPH_DEBIAN_MIRROR if set, else the first Debian archive that the system's apt sources
# name (one-line entries in sources.list and sources.list.d/*.list, deb822 stanzas in
# sources.list.d/*.sources), so that a local mirror or an apt proxy works as it does for apt.
# A Debian archive here: a deb or deb-src entry, enabled, with the component main and a suite
# of a Debian release (not -security, not another vendor's suite).  Exits 1, saying so, where
# there is none.
#
#   tools/debian-mirror.sh [APT_DIR]     (default /etc/apt; the tests pass their own)
set -euo pipefail
dir=${1:-/etc/apt}
if [ -n "${TRIBO_SPH_DEBIAN_MIRROR:-}" ]; then echo "${TRIBO_SPH_DEBIAN_MIRROR%/}"; exit 0; fi

find_mirror() {
  codename='^(buzz|rex|bo|hamm|slink|potato|woody|sarge|etch|lenny|squeeze|wheezy|jessie|stretch|buster|bullseye|bookworm|trixie|forky|duke|sid|oldoldstable|oldstable|stable|testing|unstable|experimental)(-updates|-backports|-proposed-updates)?$'
  local f
  for f in "$dir/sources.list" "$dir"/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    awk -v re="$codename" '
      { sub(/#.*/, "") }
      $1 == "deb" || $1 == "deb-src" {
        i = 2
        if ($2 ~ /^\[/) { while (i <= NF && $i !~ /\]$/) i++; i++ }
        uri = $i; suite = $(i + 1); main = 0
        for (k = i + 2; k <= NF; k++) if ($k == "main") main = 1
        if (main && suite ~ re) { print uri; exit }
      }' "$f"
  done
  for f in "$dir"/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    awk -v re="$codename" '
      function flush(   n, s, k, ok, c) {
        if (types ~ /(^| )deb(-src)?( |$)/ && enabled != "no" && comps ~ /(^| )main( |$)/ && uris != "") {
          n = split(suites, s, " "); ok = 0
          for (k = 1; k <= n; k++) if (s[k] ~ re) ok = 1
          if (ok) { split(uris, c, " "); print c[1]; found = 1; exit }
        }
        types = uris = suites = comps = enabled = ""
      }
      /^[ \t]*#/ { next }
      { sub(/#.*/, "") }
      /^[ \t]*$/ { flush(); next }
      /^[A-Za-z-]+:/ {
        key = tolower($1); sub(/:$/, "", key); val = $0; sub(/^[^:]*:[ \t]*/, "", val)
        if (key == "types") types = val; else if (key == "uris") uris = val
        else if (key == "suites") suites = val; else if (key == "components") comps = val
        else if (key == "enabled") enabled = tolower(val)
        next
      }
      /^[ \t]/ { if (key == "uris") uris = uris " " $1; else if (key == "suites") suites = suites " " $0 }
      END { if (!found) flush() }' "$f"
  done
}

candidates=$(find_mirror)
mirror=${candidates%%$'\n'*}
if [ -z "$mirror" ]; then
  echo "debian-mirror: no Debian archive in the apt sources ($dir/sources.list, $dir/sources.list.d/*.list and *.sources); name one with TRIBO_SPH_DEBIAN_MIRROR=<URI of a Debian archive>" >&2
  exit 1
fi
echo "${mirror%/}"
