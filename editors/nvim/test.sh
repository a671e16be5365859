#!/usr/bin/env bash
# Drives `cauer lsp` from a headless Neovim (test.lua) and checks its answers: the diagnostic of
# an inserted typo at the place and with the text of `cauer check`, the hover of a parameter
# (its declaration, exact value and unit) and its definition.
# Usage: editors/nvim/test.sh [path/to/cauer]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
cauer="$(realpath "${1:-$root/target/debug/cauer}")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$root/examples/submarine_actuator.bg" "$work/model.bg"
status=0
CAUER="$cauer" MODEL="$work/model.bg" OUT="$work/answers.txt" TYPO="$work/typo.bg" \
  timeout 120 nvim --headless -u NONE -i NONE -n -c "luafile $here/test.lua" >/dev/null 2>&1 \
  || status=$?
cat "$work/answers.txt" 2>/dev/null || true
fail() { echo "editors/nvim/test.sh: $*" >&2; exit 1; }
[ "$status" -eq 0 ] || fail "neovim exited with status $status"
answers="$(cat "$work/answers.txt")"
grep -qx "clean: 0" <<<"$answers" || fail "the clean example has diagnostics"
# The place and message of `cauer check` on the same text.
check="$("$cauer" check "$work/typo.bg" 2>&1 || true)"
place="$(grep -m1 -- '-->' <<<"$check" | sed 's/.*typo\.bg://')"
message="$(head -1 <<<"$check" | sed 's/^error\[\(E[0-9]*\)\]: /\1 /')"
grep -qxF "diagnostic $place $message" <<<"$answers" \
  || fail "no diagnostic \`$place $message\` (cauer check says: $(head -2 <<<"$check"))"
grep -qF 'hover: param Js = 20000 kg*m^2' <<<"$answers" || fail "the hover has no declaration"
grep -qF 'hover: value: `20000`' <<<"$answers" || fail "the hover has no value"
grep -qF 'unit: `kg*m^2`' <<<"$answers" || fail "the hover has no unit"
line="$(grep -n '^param Js' "$work/model.bg" | cut -d: -f1)"
grep -qx "definition: $line:7" <<<"$answers" || fail "the definition is not line $line, column 7"
echo "editors/nvim/test.sh: neovim $(nvim --version | head -1 | cut -d' ' -f2): diagnostics, hover and definition as expected"
