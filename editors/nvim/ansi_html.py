#!/usr/bin/env python3
"""Turns a terminal capture with colours (`tmux capture-pane -e -p`, SGR escapes) into an HTML
page of one <pre>, in the xterm 256-colour palette on a dark background. Reads stdin, writes
stdout. Used by screenshot.sh for the picture of docs/editors.md."""
import html
import re
import sys

BASE = ["#1c1c1c", "#cd3131", "#0dbc79", "#e5e510", "#2472c8", "#bc3fbc", "#11a8cd", "#e5e5e5",
        "#666666", "#f14c4c", "#23d18b", "#f5f543", "#3b8eea", "#d670d6", "#29b8db", "#ffffff"]
FG, BG = "#d4d4d4", "#1c1c1c"


def palette(n):
    if n < 16:
        return BASE[n]
    if n < 232:
        n -= 16
        steps = [0, 95, 135, 175, 215, 255]
        return "#%02x%02x%02x" % (steps[n // 36], steps[(n // 6) % 6], steps[n % 6])
    v = 8 + 10 * (n - 232)
    return "#%02x%02x%02x" % (v, v, v)


def main():
    text = sys.stdin.read()
    state = {"fg": None, "bg": None, "bold": False, "ul": False, "it": False, "rev": False}
    out = []
    pos = 0
    for m in re.finditer(r"\x1b\[([0-9;:]*)m", text):
        out.append((dict(state), text[pos:m.start()]))
        pos = m.end()
        codes = [int(c) if c else 0 for c in re.split("[;:]", m.group(1))] or [0]
        i = 0
        while i < len(codes):
            c = codes[i]
            if c == 0:
                state.update(fg=None, bg=None, bold=False, ul=False, it=False, rev=False)
            elif c == 1:
                state["bold"] = True
            elif c == 3:
                state["it"] = True
            elif c == 4:
                state["ul"] = True
            elif c == 7:
                state["rev"] = True
            elif c == 22:
                state["bold"] = False
            elif c == 23:
                state["it"] = False
            elif c == 24:
                state["ul"] = False
            elif c == 27:
                state["rev"] = False
            elif 30 <= c <= 37:
                state["fg"] = BASE[c - 30]
            elif 90 <= c <= 97:
                state["fg"] = BASE[c - 90 + 8]
            elif 40 <= c <= 47:
                state["bg"] = BASE[c - 40]
            elif 100 <= c <= 107:
                state["bg"] = BASE[c - 100 + 8]
            elif c == 39:
                state["fg"] = None
            elif c == 49:
                state["bg"] = None
            elif c in (38, 48) and i + 1 < len(codes):
                key = "fg" if c == 38 else "bg"
                if codes[i + 1] == 5 and i + 2 < len(codes):
                    state[key] = palette(codes[i + 2])
                    i += 2
                elif codes[i + 1] == 2 and i + 4 < len(codes):
                    state[key] = "#%02x%02x%02x" % tuple(codes[i + 2:i + 5])
                    i += 4
            i += 1
    out.append((dict(state), text[pos:]))
    spans = []
    for s, chunk in out:
        if not chunk:
            continue
        fg, bg = s["fg"] or FG, s["bg"] or BG
        if s["rev"]:
            fg, bg = bg, fg
        style = f"color:{fg};background:{bg}"
        if s["bold"]:
            style += ";font-weight:bold"
        if s["it"]:
            style += ";font-style:italic"
        if s["ul"]:
            style += ";text-decoration:underline"
        spans.append(f'<span style="{style}">{html.escape(chunk)}</span>')
    print(f"""<!doctype html><html><head><meta charset="utf-8"><style>
body {{ margin: 0; background: {BG}; }}
pre {{ margin: 8px; font: 15px/1.2 'DejaVu Sans Mono', monospace; color: {FG}; }}
</style></head><body><pre>{''.join(spans)}</pre></body></html>""")


main()
