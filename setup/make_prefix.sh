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
# The launchers are copies with one line changed: YADE's servers (a Python prompt, XMLRPC, yade-batch's
# HTTP page) listen on every interface in every process; ours only when asked, on localhost
# (yade_scripts/local_servers.py). A YADE whose launchers lack those lines stops the set-up here.
patch() {  # file, the line as YADE has it, its replacement
  grep -qF -- "$2" "$1" || { echo "make_prefix.sh: '$2' not found in $1: YADE's launcher changed" >&2; exit 1; }
  python3 -c 'import sys; f, a, b = sys.argv[1:]; t = open(f).read(); open(f, "w").write(t.replace(a, b, 1))' "$1" "$2" "$3"
}
cp "$install/bin/yade" "$install/bin/yade-batch" "$prefix.tmp/bin/"
patch "$prefix.tmp/bin/yade" "	yade.remote.runServers()" "	import local_servers; local_servers.start()  # make_prefix.sh"
patch "$prefix.tmp/bin/yade-batch" "server=HTTPServer(('',port),HttpStatsServer)" \
  "import local_servers; host=local_servers.http_host(); server=HTTPServer((host,port),HttpStatsServer) if host else None  # make_prefix.sh"
patch "$prefix.tmp/bin/yade-batch" "import _thread; _thread.start_new_thread(server.serve_forever,())" \
  "import _thread; server and _thread.start_new_thread(server.serve_forever,())"
patch "$prefix.tmp/bin/yade-batch" 'print("http://localhost:%d shows batch summary"%port)' \
  'server and print("http://localhost:%d shows batch summary"%port)'
chmod +x "$prefix.tmp/bin/"*
[ -d "$install/share" ] && ln -s "$install/share" "$prefix.tmp/share"
echo "$install $(sha256sum "$0" | cut -c1-12)" > "$prefix.tmp/.install"
rm -rf "$prefix" && mv "$prefix.tmp" "$prefix"
