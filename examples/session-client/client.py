#!/usr/bin/env python3
"""A host driving vaultgraph through the JSON-lines session protocol (standard library only):
start `vaultgraph session GRAPH`, ask for a metric, change a param, ask again, print stats.

usage: client.py VAULTGRAPH GRAPH
"""
import json
import subprocess
import sys


class Session:
    def __init__(self, exe, graph):
        self.p = subprocess.Popen([exe, "session", graph], stdin=subprocess.PIPE,
                                  stdout=subprocess.PIPE, text=True)
        self.next_id = 0

    def ask(self, **request):
        self.next_id += 1
        request["id"] = self.next_id
        self.p.stdin.write(json.dumps(request) + "\n")
        self.p.stdin.flush()
        reply = json.loads(self.p.stdout.readline())
        assert reply["id"] == self.next_id, reply
        if not reply["ok"]:
            raise RuntimeError("\n".join(d["text"] for d in reply["error"]))
        return reply.get("value")

    def close(self):
        self.ask(op="quit")
        return self.p.wait()


def main(exe, graph):
    s = Session(exe, graph)
    net = s.ask(op="get", output="vault")
    print("vertices", len(net["vertices"]), "max z %.6f" % max(v[2] for v in net["vertices"]))
    s.ask(op="set", param="ld.density", value=25.0)
    net = s.ask(op="get", output="vault")
    print("after a heavier masonry (25 kN/m3): max z %.6f" % max(v[2] for v in net["vertices"]))
    try:
        s.ask(op="set", param="ld.densty", value=1)
    except RuntimeError as e:
        print("error:", e)
    stats = s.ask(op="stats")["nodes"]
    print("evaluations", {k: v["evaluations"] for k, v in sorted(stats.items())})
    return s.close()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
