#!/usr/bin/python3
"""Free UDP ports on 127.0.0.1 for the shell tests, taken from the kernel
(bind to port 0), as tests/support/ports.h does for the C++ tests.

    free_ports.py N                 N different free ports, one line, space-separated
    free_ports.py N --consecutive   the first of N consecutive free ports
"""
import socket
import sys


def bound(port):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        s.bind(("127.0.0.1", port))
    except OSError:
        s.close()
        return None
    return s


def main():
    n = int(sys.argv[1])
    if "--consecutive" in sys.argv[2:]:
        for _ in range(100):
            first = bound(0)
            base = first.getsockname()[1]
            held = [first] + [bound(base + i) if base + i <= 65535 else None for i in range(1, n)]
            for s in held:
                if s:
                    s.close()
            if all(held):
                print(base)
                return 0
        sys.exit(f"free_ports.py: no {n} consecutive free UDP ports")
    held = [bound(0) for _ in range(n)]
    print(" ".join(str(s.getsockname()[1]) for s in held))
    for s in held:
        s.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
