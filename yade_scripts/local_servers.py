"""YADE's remote servers, only when asked and only on localhost. YADE starts a Python prompt (port 9000,
a 6-letter cookie) and an XMLRPC info server (port 21000, no authentication) on every interface in every
process; yade-batch adds an HTTP summary (port 9080). Our launchers (setup/make_prefix.sh) call start()
instead: nothing listens unless COHESIVE_YADE_SERVERS=localhost, and then on 127.0.0.1 alone."""
import os
import sys

ASK = 'COHESIVE_YADE_SERVERS'


def wanted():
    value = os.environ.get(ASK, '')
    if value not in ('', 'localhost'):
        sys.exit(f"ERROR: {ASK} = {value!r}: must be 'localhost' (servers on 127.0.0.1) or unset (no servers)")
    return value == 'localhost'


def start():
    """In yade: the prompt and the info server on 127.0.0.1, if asked (yade.remote.runServers' own code,
    bound to the loopback address)."""
    if not wanted():
        return
    import socket
    from xmlrpc.server import SimpleXMLRPCServer

    import yade.remote as remote
    srv = remote.GenericTCPServer(handler=remote.PythonConsoleSocketEmulator, title='TCP python prompt', cookie=True,
                                  minPort=9000, host='127.0.0.1')
    import yade
    yade.runtime.cookie = srv.server.cookie
    for port in range(21000, 65535):
        try:
            info = SimpleXMLRPCServer(('127.0.0.1', port), logRequests=False, allow_none=True)
            break
        except socket.error:
            continue
    else:
        raise RuntimeError('no free port for the XMLRPC info server in 21000-65535')
    info.register_instance(remote.InfoProvider())
    remote._runInBackground(info.serve_forever)
    print(f'XMLRPC info provider on http://localhost:{port}', flush=True)  # yade-batch reads this line


def http_host():
    """In yade-batch: the address of its HTTP summary, or None for none."""
    return '127.0.0.1' if wanted() else None
