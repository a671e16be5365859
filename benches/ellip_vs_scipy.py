#!/usr/bin/env python3
"""Elliptic ladders against scipy.signal.ellip: |H(jw)| of cauer's doubly terminated ladder next
to scipy's analog elliptic design, orders 3 to 11 (odd).

Run from the repository root with a Python that has scipy (for this script only; scipy is never
a dependency of cauer):

    cargo build --release --bin cauer
    python3 benches/ellip_vs_scipy.py [path/to/cauer]

For each order n, `cauer realize --prototype elliptic --order n --ripple-db 0.5 --stop-db 40
--source 1 --load 1 --json` gives the ladder's element values; the script recomputes the
ladder's transfer V2/Es from those values alone (the ABCD product of its arms,
H = R2 / (A R2 + B + R1 (C R2 + D))), doubles it (between equal terminations the peak of
|V2/Es| is 1/2) and compares it in dB with scipy.signal.ellip(n, 0.5, 40, 1, analog=True) at
1,000 logarithmically spaced frequencies from 0.1 to 10 rad/s (pass and stop bands). Points
within 60 dB of a transmission zero's null (attenuation above stop_db + 60 dB) are left out of
the maximum, since the dB difference of two nulls is meaningless there; the script says how
many.
"""

import json
import subprocess
import sys

import numpy as np
from scipy import signal

RIPPLE = 0.5
STOP = 40.0


def arm_impedance(parts, s):
    """The impedance of one arm from its parts (`alone`, `in series`, `in parallel`)."""
    zs = []
    for p in parts:
        v = p["value"]
        if p["element"] == "L":
            zs.append(s * v)
        elif p["element"] == "C":
            zs.append(1.0 / (s * v))
        else:
            zs.append(v + 0j)
    within = parts[0]["within"]
    if within == "in parallel":
        return 1.0 / sum(1.0 / z for z in zs)
    return sum(zs)


def ladder_transfer(doc, w):
    """V2/Es of the ladder at the frequencies w, from its element values."""
    arms = {}
    for p in doc["parts"]:
        arms.setdefault(p["arm"], []).append(p)
    r1, r2 = doc["source"], doc["load"]
    out = []
    for wk in w:
        s = 1j * wk
        a, b, c, d = 1.0 + 0j, 0j, 0j, 1.0 + 0j
        for k in sorted(arms):
            parts = arms[k]
            z = arm_impedance(parts, s)
            if parts[0]["placement"] == "series":
                m = (1.0, z, 0.0, 1.0)
            else:
                m = (1.0, 0.0, 1.0 / z, 1.0)
            a, b, c, d = (
                a * m[0] + b * m[2],
                a * m[1] + b * m[3],
                c * m[0] + d * m[2],
                c * m[1] + d * m[3],
            )
        out.append(r2 / (a * r2 + b + r1 * (c * r2 + d)))
    return np.array(out)


def main():
    cauer = sys.argv[1] if len(sys.argv) > 1 else "target/release/cauer"
    w = np.logspace(-1, 1, 1000)
    print(f"| order | max dB difference (pass band, w <= 1) | max dB difference (all kept) | points left out |")
    print("|---|---|---|---|")
    worst = 0.0
    for n in range(3, 12, 2):
        doc = json.loads(
            subprocess.check_output(
                [
                    cauer,
                    "realize",
                    "--prototype",
                    "elliptic",
                    "--order",
                    str(n),
                    "--ripple-db",
                    str(RIPPLE),
                    "--stop-db",
                    str(STOP),
                    "--source",
                    "1",
                    "--load",
                    "1",
                    "--json",
                ]
            )
        )
        ours = 20 * np.log10(np.abs(2.0 * ladder_transfer(doc, w)))
        b, a = signal.ellip(n, RIPPLE, STOP, 1.0, analog=True)
        _, h = signal.freqs(b, a, worN=w)
        theirs = 20 * np.log10(np.abs(h))
        keep = theirs > -(STOP + 60.0)
        diff = np.abs(ours - theirs)
        passband = diff[w <= 1.0].max()
        kept = diff[keep].max()
        worst = max(worst, kept)
        print(f"| {n} | {passband:.3e} | {kept:.3e} | {int((~keep).sum())} |")
    print(f"\nmax over orders 3-11: {worst:.3e} dB")


if __name__ == "__main__":
    main()
