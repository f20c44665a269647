#!/usr/bin/env bash
# Build YADE once per machine into a cache outside the checkout.
#   cache:  ${COHESIVE_CACHE:-~/.cache/cohesive-flows}/yade-<version>-<config hash>/{build,install}
#   source: $YADE_SOURCE_DIR (a source tree), or $YADE_SOURCE_TARBALL (a tarball), or
#           Debian's source archive (trixie), checked against the sha256 in setup/yade.env.
# Prints the install prefix on its last line. A valid cache (install/.complete) returns at once;
# with --check, a missing one is an error instead of a build.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/yade.env"

cache_root=${COHESIVE_CACHE:-$HOME/.cache/cohesive-flows}
key="yade-$YADE_VERSION-$(printf '%s\n' "$YADE_CMAKE_FLAGS" "$YADE_PYTHON" "${YADE_SOURCE_DIR:-}" | sha256sum | cut -c1-10)"
dir="$cache_root/$key"
if [ -f "$dir/install/.complete" ]; then
  echo "$dir/install"; exit 0
fi
if [ "${1:-}" = "--check" ]; then  # report a missing cache instead of building
  echo "no valid YADE build in $dir: run 'make setup'" >&2; exit 1
fi
mkdir -p "$cache_root/src" "$dir"

log() { echo "[build_yade] $*" >&2; }

fetch_tarball() {  # -> path of a verified tarball
  local tb="$cache_root/src/$YADE_TARBALL"
  if [ -n "${YADE_SOURCE_TARBALL:-}" ]; then tb=$YADE_SOURCE_TARBALL; fi
  if [ ! -f "$tb" ]; then
    log "fetching $YADE_TARBALL from Debian's source archive (trixie)"
    local tmp; tmp=$(mktemp -d)
    mkdir -p "$tmp/lists/partial" "$tmp/parts"
    # The deb-src entry reuses the mirror of this machine's own Debian sources.
    local uri
    uri=$(awk '/^URIs:/{print $2; exit}' /etc/apt/sources.list.d/*.sources 2>/dev/null || true)
    [ -n "$uri" ] || uri=$(awk '$1=="deb"{print $2; exit}' /etc/apt/sources.list 2>/dev/null || true)
    [ -n "$uri" ] || { log "no Debian mirror found in /etc/apt; set YADE_SOURCE_TARBALL"; exit 1; }
    printf 'Types: deb-src\nURIs: %s\nSuites: trixie\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
      "$uri" > "$tmp/parts/trixie-src.sources"
    local opts=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$tmp/parts" -o "Dir::State::Lists=$tmp/lists")
    apt-get "${opts[@]}" update >&2
    local url
    url=$(apt-get "${opts[@]}" source --print-uris "yade=$YADE_DEB_VERSION" | awk -v f="$YADE_TARBALL" '$2==f{gsub("\x27","",$1); print $1}')
    [ -n "$url" ] || { log "the archive lists no $YADE_TARBALL"; exit 1; }
    /usr/lib/apt/apt-helper download-file "$url" "$tb.part" "SHA256:$YADE_TARBALL_SHA256" >&2
    mv "$tb.part" "$tb"
    rm -rf "$tmp"
  fi
  echo "$YADE_TARBALL_SHA256  $tb" | sha256sum -c --quiet - >&2 || {
    log "sha256 of $tb is not $YADE_TARBALL_SHA256"; exit 1; }
  echo "$tb"
}

if [ -n "${YADE_SOURCE_DIR:-}" ]; then
  src=$YADE_SOURCE_DIR
else
  src="$cache_root/src/trunk-$YADE_VERSION"
  if [ ! -f "$src/CMakeLists.txt" ]; then
    tb=$(fetch_tarball)
    tar -C "$cache_root/src" -xjf "$tb"
  fi
fi

export PATH=/usr/bin:$PATH   # the system python, not a pyenv one
export CCACHE_DIR=${CCACHE_DIR:-$cache_root/ccache}
jobs=${JOBS:-$(nproc)}
start=$(date +%s)
# shellcheck disable=SC2086
cmake -S "$src" -B "$dir/build" $YADE_CMAKE_FLAGS \
  -DCMAKE_INSTALL_PREFIX="$dir/install" -DYADE_VERSION="$YADE_VERSION" \
  -DPYTHON_VERSION=3.11 -DUSER_DEFINED_PYTHON_EX="$YADE_PYTHON" -DPYTHON_EXECUTABLE="$YADE_PYTHON" >&2
cmake --build "$dir/build" -j "$jobs" >&2
cmake --install "$dir/build" >&2
touch "$dir/install/.complete"
log "built in $(( $(date +%s) - start )) s"
echo "$dir/install"
