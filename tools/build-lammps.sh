#!/usr/bin/env bash
# Build a stock LAMMPS with the PLUGIN package from Debian's source package and install it
# into a cache outside the repository.  Prints the install prefix on its last line.
#
#   tools/build-lammps.sh [--source-only] [stable|unstable]
#
# stable   : LAMMPS 4 Feb 2025, Debian 13 (trixie) source package 20250204+dfsg.1-2 (default)
# unstable : LAMMPS 4 Jul 2026, Debian unstable (sid) source package 20260704+dfsg-2
#
# The cache lives in ${TRIBO_SPH_CACHE:-$HOME/.cache/tribo-sph}/lammps-<version>-<options hash>;
# a build is published there only after `make install` succeeded, so a failed build never
# leaves a directory that looks complete.
#
# --source-only: no build: fetch, verify and unpack the source package only, and print on the
# last line a directory with its src/ and cmake/ (tools/check-lammps-headers.sh compiles the
# plugin against it): ${TRIBO_SPH_CACHE:-$HOME/.cache/tribo-sph}/lammps-source-<package version>,
# kept there (published complete or not at all), or the copy in a completed build of that
# package version.
set -euo pipefail

source_only=0
if [ "${1:-}" = --source-only ]; then source_only=1; shift; fi
flavour=${1:-stable}
case "$flavour" in
  stable)   suite=trixie; pkgver=20250204+dfsg.1-2; lmpdate="4 Feb 2025" ;;
  unstable) suite=sid;    pkgver=20260704+dfsg-2;   lmpdate="4 Jul 2026" ;;
  *) echo "build-lammps: unknown flavour '$flavour' (use stable or unstable)" >&2; exit 2 ;;
esac
upver=${pkgver%-*}

cache=${TRIBO_SPH_CACHE:-$HOME/.cache/tribo-sph}
jobs=${TRIBO_SPH_JOBS:-$(nproc)}
libdir=/usr/lib/$(gcc -print-multiarch)

# Everything that changes the binary goes into the options list and so into the cache key.
opts=(
  -D CMAKE_BUILD_TYPE=Release
  -D BUILD_SHARED_LIBS=on -D BUILD_MPI=on -D BUILD_OMP=on -D LAMMPS_SIZES=smallbig
  -D PKG_PLUGIN=on -D PKG_OPENMP=on
  -D PKG_MACHDYN=on -D DOWNLOAD_EIGEN3=no
  -D PKG_SPH=on -D PKG_RHEO=on -D PKG_BPM=on
  -D PKG_EXTRA-PAIR=on -D PKG_EXTRA-FIX=on -D PKG_GRANULAR=on
  -D "LAPACK_LIBRARIES=$libdir/liblapack.so;$libdir/libblas.so"
  -D "BLAS_LIBRARIES=$libdir/libblas.so"
  -D "CMAKE_SHARED_LINKER_FLAGS=-Wl,--no-as-needed -llapack -lblas"
  -D "CMAKE_EXE_LINKER_FLAGS=-Wl,--no-as-needed -llapack -lblas"
  -D LAMMPS_INSTALL_RPATH=on -D CMAKE_INSTALL_LIBDIR=lib
)
key=$(printf '%s\n' "$pkgver" "${opts[@]}" "$(gcc -dumpversion)" | sha256sum | cut -c1-12)
prefix=$cache/lammps-$upver-$key
srccache=$cache/lammps-source-$pkgver

if [ $source_only = 1 ]; then
  if [ -f "$srccache/.complete" ]; then
    echo "build-lammps: using the cached source of LAMMPS $lmpdate in $srccache" >&2
    echo "$srccache"
    exit 0
  fi
  # a completed build of this package version (any options) keeps src/ and cmake/ too
  for d in "$cache/lammps-$upver-"*; do
    if [ -f "$d/.complete" ] && [ "$(head -n 1 "$d/.complete")" = "$pkgver" ] &&
       [ -f "$d/share/lammps/src/lammpsplugin.h" ]; then
      echo "build-lammps: using the source of LAMMPS $lmpdate in the cached build $d" >&2
      echo "$d/share/lammps"
      exit 0
    fi
  done
elif [ -f "$prefix/.complete" ]; then
  echo "build-lammps: using cached LAMMPS $lmpdate in $prefix" >&2
  echo "$prefix"
  exit 0
fi

tools=(cmake ninja mpicxx gcc xz)
if [ $source_only = 1 ]; then tools=(apt-get xz); fi
for tool in "${tools[@]}"; do
  command -v $tool >/dev/null || { echo "build-lammps: '$tool' is missing; run tools/setup.sh as root first" >&2; exit 1; }
done

# The Debian archive to fetch the source package from: TRIBO_SPH_DEBIAN_MIRROR, or the first
# Debian archive in the system's apt sources (tools/debian-mirror.sh), ranked: the first one
# whose signed Sources index lists the package
mirrors=$("$(dirname "${BASH_SOURCE[0]}")/debian-mirror.sh" --all) || exit 1
mkdir -p "$cache"
work=$(mktemp -d "$cache/.$([ $source_only = 1 ] && echo source || echo build)-$upver.XXXXXX")
trap 'rm -rf "$work"' EXIT

# apt's own source download against a private sources list: the system's apt configuration
# stays untouched, and the Sources index (signed, checked by apt) gives the checksum.
apt_opts=(-o "Dir::Etc::SourceList=$work/sources.list" -o Dir::Etc::SourceParts=/dev/null
          -o "Dir::State::Lists=$work/lists" -o "Dir::Cache=$work/cache" -o Acquire::Languages=none
          -o APT::Sandbox::User=root)
mkdir -p "$work/lists/partial" "$work/cache/archives/partial" "$work/src"
want="" mirror=""
for m in $mirrors; do
  echo "deb-src $m $suite main" > "$work/sources.list"
  rm -rf "$work/lists" && mkdir -p "$work/lists/partial"
  echo "build-lammps: fetching the Sources index of Debian $suite from $m" >&2
  apt-get "${apt_opts[@]}" update >&2 || { echo "build-lammps: $m gave no Sources index" >&2; continue; }
  # the orig tarball's name (.tar.xz or .tar.gz) and sha256 from the signed Sources index
  read -r want orig < <(apt-cache "${apt_opts[@]}" showsrc lammps 2>/dev/null |
         awk -v v="$pkgver" -v f="lammps_$upver.orig.tar." '/^Package:/{ok=0} /^Version:/{ok=($2==v)}
              /^Checksums-Sha256:/{s=1; next} /^[^ ]/{s=0}
              ok && s && index($3, f) == 1 {print $1, $3; exit}') || true
  if [ -n "${want:-}" ]; then mirror=$m; break; fi
  echo "build-lammps: $m does not list lammps $pkgver in Debian $suite" >&2
done
if [ -z "$mirror" ]; then
  echo "build-lammps: no archive of the apt sources ($(echo $mirrors)) lists lammps $pkgver (or its orig tarball) in Debian $suite; cannot verify a download (set TRIBO_SPH_DEBIAN_MIRROR to an archive that carries $suite)" >&2
  exit 1
fi
# The archive answers 404 for this version's .dsc, so apt exits non-zero even when the
# tarball arrived: the checksum below, not apt's exit code, is the verdict.
(cd "$work/src" && apt-get "${apt_opts[@]}" source --download-only "lammps=$pkgver" >&2) ||
  echo "build-lammps: apt-get source reported an error (expected: the .dsc is missing); checking the tarball" >&2
if [ ! -f "$work/src/$orig" ]; then
  echo "build-lammps: $orig did not arrive from $mirror" >&2
  exit 1
fi
got=$(sha256sum "$work/src/$orig" | cut -d' ' -f1)
if [ "$got" != "$want" ]; then
  echo "build-lammps: checksum mismatch for $orig: got $got, the signed Sources index says $want" >&2
  exit 1
fi
echo "build-lammps: $orig verified (sha256 $got)" >&2

# stable's tarball has a top directory, unstable's has none
mkdir -p "$work/src/tree"
tar -xf "$work/src/$orig" -C "$work/src/tree"
cmakelists=$(find "$work/src/tree" -mindepth 2 -maxdepth 3 -path '*/cmake/CMakeLists.txt' | sort | head -1)
if [ -z "$cmakelists" ]; then
  echo "build-lammps: $orig holds no LAMMPS source tree (no */cmake/CMakeLists.txt)" >&2
  exit 1
fi
srcdir=$(dirname "$(dirname "$cmakelists")")
if [ $source_only = 1 ]; then
  grep -q "\"$lmpdate\"" "$srcdir/src/version.h" ||
    { echo "build-lammps: $orig's src/version.h does not say $lmpdate" >&2; exit 1; }
  # src/ and cmake/ only (55 MB of the 465 MB tree)
  mkdir "$work/pub"
  mv "$srcdir/src" "$srcdir/cmake" "$work/pub/"
  printf '%s\n' "$pkgver" > "$work/pub/.complete"
  if ! mv -T "$work/pub" "$srccache" 2>/dev/null; then
    # a run beside this one published it meanwhile, or an incomplete copy is in the way
    if [ ! -f "$srccache/.complete" ]; then rm -rf "$srccache"; mv -T "$work/pub" "$srccache"; fi
  fi
  echo "build-lammps: unpacked the source of LAMMPS $lmpdate into $srccache" >&2
  echo "$srccache"
  exit 0
fi
echo "build-lammps: building LAMMPS $lmpdate with $jobs jobs (several minutes)" >&2
cmake -S "$srcdir/cmake" -B "$work/build" -G Ninja -D "CMAKE_INSTALL_PREFIX=$prefix" "${opts[@]}" >&2
cmake --build "$work/build" -j "$jobs" >&2
rm -rf "$prefix"
cmake --install "$work/build" >&2
# Plugins compile against the full source tree (the installed headers are only the library API).
mkdir -p "$prefix/share/lammps"
cp -a "$srcdir/src" "$prefix/share/lammps/src"
cp -a "$srcdir/cmake" "$prefix/share/lammps/cmake"
# (the help text in a variable, and no grep -q in a pipe: closing the pipe early would make
# the writer die of SIGPIPE, which pipefail reports as a failure)
help=$("$prefix/bin/lmp" -h)
grep -q "$lmpdate" <<<"$help" ||
  { echo "build-lammps: the installed lmp does not report $lmpdate" >&2; exit 1; }
sed -n '/Installed packages:/,/^List of individual/p' <<<"$help" | grep -w PLUGIN >/dev/null ||
  { echo "build-lammps: the installed lmp lacks the PLUGIN package" >&2; exit 1; }
printf '%s\n' "$pkgver" "${opts[@]}" > "$prefix/.complete"
echo "build-lammps: installed LAMMPS $lmpdate into $prefix" >&2
echo "$prefix"
