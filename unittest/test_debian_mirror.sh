#!/usr/bin/env bash
# tools/debian-mirror.sh on apt configurations written here: one-line and deb822 entries,
# options in brackets, comments inside a stanza, disabled stanzas, other vendors' and
# security suites, none at all, and the TRIBO_SPH_DEBIAN_MIRROR override.
#   test_debian_mirror.sh <path of tools/debian-mirror.sh>
set -uo pipefail
script=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0 failed=0
n=0

# case NAME EXPECTED (a URI, or "error") with the files given as NAME=TEXT on stdin, one per
# heredoc section separated by lines '--- path'
case_() {
  local name=$1 want=$2 dir=$tmp/case$((n++)) file=""
  mkdir -p "$dir/sources.list.d"
  while IFS= read -r line; do
    if [[ $line == "--- "* ]]; then file=$dir/${line#--- }; : > "$file"; else printf '%s\n' "$line" >> "$file"; fi
  done
  local got rc
  got=$(env -u TRIBO_SPH_DEBIAN_MIRROR "$script" "$dir" 2>"$dir/err"); rc=$?
  if [ "$want" = error ]; then
    if [ $rc -ne 0 ] && grep -q "no Debian archive in the apt sources" "$dir/err"; then
      passed=$((passed + 1)); echo "ok: $name"
    else failed=$((failed + 1)); echo "FAILED: $name (rc $rc, got '$got')"; fi
  elif [ $rc -eq 0 ] && [ "$got" = "$want" ]; then
    passed=$((passed + 1)); echo "ok: $name"
  else
    failed=$((failed + 1)); echo "FAILED: $name (rc $rc, got '$got', want '$want'; $(cat "$dir/err"))"
  fi
}

case_ "deb822 with comments inside the stanza, security after it" http://mirror.example/debian <<'X'
--- sources.list.d/debian.sources
Types: deb
# a snapshot of the archive
URIs: http://mirror.example/debian/
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg

Types: deb
URIs: http://mirror.example/debian-security
Suites: bookworm-security
Components: main
X

case_ "one-line entry with options in brackets" http://proxy.example:3142/debian <<'X'
--- sources.list
# deb http://commented.example/debian bookworm main
deb [arch=amd64 signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://proxy.example:3142/debian bookworm main contrib
X

case_ "other vendors and security only: none" error <<'X'
--- sources.list.d/vendor.sources
Types: deb
URIs: https://vendor.example/node_20.x
Suites: nodistro
Components: main

--- sources.list.d/cloud.list
deb https://vendor.example/apt cloud-sdk-bookworm main
deb http://mirror.example/debian-security bookworm-security main
X

case_ "a disabled stanza is skipped" http://second.example/debian <<'X'
--- sources.list.d/a.sources
Types: deb
URIs: http://first.example/debian
Suites: trixie
Components: main
Enabled: no

Types: deb-src
URIs: http://second.example/debian
 http://third.example/debian
Suites: sid
Components: contrib main
X

case_ "a suite without main is skipped" http://main.example/debian <<'X'
--- sources.list
deb http://nomain.example/debian bookworm contrib non-free
deb http://main.example/debian stable main
X

case_ "no apt sources at all" error <<'X'
--- sources.list
X

case_ "another vendor's 'stable main' ranks after the Debian-signed archive" http://mirror.example/debian <<'X'
--- sources.list.d/browser.list
deb [arch=amd64 signed-by=/usr/share/keyrings/vendor.gpg] https://vendor.example/linux/deb stable main
--- sources.list.d/debian.sources
Types: deb
URIs: http://mirror.example/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
X

case_ "apt's order within a rank: sources.list.d by file name, .list and .sources alike" http://a.example/debian <<'X'
--- sources.list.d/b.list
deb http://b.example/debian trixie main
--- sources.list.d/a.sources
Types: deb
URIs: http://a.example/debian
Suites: trixie
Components: main
X

# --all: every candidate, ranked (the Debian-signed one, then the unsigned, then the vendor's)
printf 'deb [signed-by=/k/vendor.gpg] https://vendor.example/deb stable main\ndeb http://plain.example/debian sid main\ndeb [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://signed.example/debian sid main\n' > "$tmp/all.list"
mkdir -p "$tmp/allcase/sources.list.d" && cp "$tmp/all.list" "$tmp/allcase/sources.list"
got=$(env -u TRIBO_SPH_DEBIAN_MIRROR "$script" --all "$tmp/allcase" | tr '\n' ' ')
if [ "$got" = "http://signed.example/debian http://plain.example/debian https://vendor.example/deb " ]; then
  passed=$((passed + 1)); echo "ok: --all ranks the candidates"
else failed=$((failed + 1)); echo "FAILED: --all ranks the candidates (got '$got')"; fi

# the override wins over the apt sources
got=$(TRIBO_SPH_DEBIAN_MIRROR=http://override.example/debian/ "$script" "$tmp/case0")
if [ "$got" = http://override.example/debian ]; then passed=$((passed + 1)); echo "ok: override"
else failed=$((failed + 1)); echo "FAILED: override (got '$got')"; fi

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
