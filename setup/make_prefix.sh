#!/usr/bin/env bash
# A per-checkout YADE prefix: links to the cached YADE install plus our plugin, so that YADE (which
# loads every lib*.so under its library directory, moved by YADE_PREFIX) finds both.
#   usage: make_prefix.sh INSTALL_DIR PLUGIN_SO PREFIX_DIR
set -euo pipefail
install=$1 plugin=$2 prefix=$3
libyade=$(find "$install" -name libyade.so -print -quit)
[ -n "$libyade" ] || { echo "no libyade.so under $install" >&2; exit 1; }
libdir_rel=${libyade#"$install"/}; libdir_rel=$(dirname "$libdir_rel")   # e.g. lib/x86_64-linux-gnu/yade
rm -rf "$prefix.tmp" && mkdir -p "$prefix.tmp/$libdir_rel" "$prefix.tmp/bin"
for f in "$install/$libdir_rel"/*; do ln -s "$f" "$prefix.tmp/$libdir_rel/"; done
ln -s "$(realpath "$plugin")" "$prefix.tmp/$libdir_rel/$(basename "$plugin")"
for f in "$install"/bin/*; do ln -s "$f" "$prefix.tmp/bin/"; done
[ -d "$install/share" ] && ln -s "$install/share" "$prefix.tmp/share"
echo "$install" > "$prefix.tmp/.install"
rm -rf "$prefix" && mv "$prefix.tmp" "$prefix"
