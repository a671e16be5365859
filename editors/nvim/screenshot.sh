#!/usr/bin/env bash
# Renders the picture of docs/editors.md (docs/editor-neovim.png): Neovim (screenshot.lua) in a
# tmux window of 100 x 30 cells as the client of `cauer lsp`, captured with its colours
# (`tmux capture-pane -e`), turned into HTML (ansi_html.py) and photographed by headless
# Chromium. Usage: editors/nvim/screenshot.sh [path/to/cauer] [out.png]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
cauer="$(realpath "${1:-$root/target/debug/cauer}")"
out="$(realpath -m "${2:-$root/docs/editor-neovim.png}")"
work="$(mktemp -d)"
trap 'tmux kill-session -t cauer-shot 2>/dev/null || true; rm -rf "$work"' EXIT
cp "$root/examples/submarine_actuator.bg" "$work/model.bg"
tmux new-session -d -s cauer-shot -x 100 -y 30 \
  "CAUER='$cauer' MODEL='$work/model.bg' TERM=xterm-256color nvim -u NONE -i NONE -n \
     -c 'luafile $here/screenshot.lua'"
sleep "${SHOT_WAIT:-15}"
tmux capture-pane -t cauer-shot -e -p > "$work/screen.ansi"
python3 "$here/ansi_html.py" < "$work/screen.ansi" > "$work/screen.html"
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars \
  --screenshot="$out" --window-size=920,560 "file://$work/screen.html" 2>/dev/null
echo "wrote $out"
