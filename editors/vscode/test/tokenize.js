// Tokenizes every example `.bg` file (and every ```bg block of docs/) with the TextMate grammar,
// through vscode-textmate and vscode-oniguruma (the engine VS Code uses), and checks:
// - every line tokenizes;
// - every `#` comment outside a string is scoped as a comment, every statement keyword at the
//   start of a line as a keyword, and every element kind at the start of a line in a block as
//   an element type;
// - the scopes of examples/brune_biquadratic.bg equal the snapshot `brune_biquadratic.scopes`
//   (write it anew with UPDATE=1 and review the diff).
"use strict";
const fs = require("fs");
const path = require("path");
const vsctm = require("vscode-textmate");
const oniguruma = require("vscode-oniguruma");

const root = path.resolve(__dirname, "..", "..", "..");
const grammarPath = path.join(__dirname, "..", "syntaxes", "bg.tmLanguage.json");
const snapshotPath = path.join(__dirname, "brune_biquadratic.scopes");

const wasm = fs.readFileSync(path.join(require.resolve("vscode-oniguruma"), "..", "onig.wasm")).buffer;

async function main() {
  await oniguruma.loadWASM(wasm);
  const registry = new vsctm.Registry({
    onigLib: Promise.resolve({
      createOnigScanner: (patterns) => new oniguruma.OnigScanner(patterns),
      createOnigString: (s) => new oniguruma.OnigString(s),
    }),
    loadGrammar: async (scopeName) =>
      scopeName === "source.bg"
        ? vsctm.parseRawGrammar(fs.readFileSync(grammarPath, "utf8"), grammarPath)
        : null,
  });
  const grammar = await registry.loadGrammar("source.bg");

  const sources = [];
  const examples = path.join(root, "examples");
  for (const f of fs.readdirSync(examples).sort()) {
    if (f.endsWith(".bg")) sources.push([path.join("examples", f), fs.readFileSync(path.join(examples, f), "utf8")]);
  }
  const docs = path.join(root, "docs");
  for (const f of fs.readdirSync(docs).sort()) {
    if (!f.endsWith(".md")) continue;
    const text = fs.readFileSync(path.join(docs, f), "utf8");
    const re = /```bg\n([\s\S]*?)```/g;
    let m;
    let k = 0;
    while ((m = re.exec(text)) !== null) sources.push([`docs/${f}#${++k}`, m[1]]);
  }

  const statement = /^\s*(param|plant|bondgraph|chain|bond|port|derive|synthesize|check|expand|reduce|realize|plot|simulate|compare|fit|series|shunt)\b/;
  const element = /^\s*(Se|Sf|R|C|I|TF|GY|MTF|MGY)\s+[A-Za-z_]/;
  let failures = 0;
  let lines = 0;
  const fail = (where, why) => {
    failures++;
    console.error(`${where}: ${why}`);
  };
  const scopesOf = (text) => {
    const out = [];
    let stack = vsctm.INITIAL;
    text.split("\n").forEach((line) => {
      const r = grammar.tokenizeLine(line, stack);
      out.push({ line, tokens: r.tokens });
      stack = r.ruleStack;
    });
    return { out };
  };
  const scopeAt = (tokens, index) => {
    const t = tokens.find((t) => t.startIndex <= index && index < t.endIndex);
    return t ? t.scopes : [];
  };
  for (const [name, text] of sources) {
    const { out } = scopesOf(text);
    out.forEach(({ line, tokens }, n) => {
      lines++;
      const where = `${name}:${n + 1}`;
      const hash = line.indexOf("#");
      const quote = line.indexOf('"');
      if (hash >= 0 && (quote < 0 || quote > hash)) {
        if (!scopeAt(tokens, hash).includes("comment.line.number-sign.bg")) fail(where, "a comment is not a comment");
      }
      const s = statement.exec(line);
      if (s) {
        const at = line.indexOf(s[1]);
        const scopes = scopeAt(tokens, at).join(" ");
        if (!/keyword\.control/.test(scopes)) fail(where, `\`${s[1]}\` is not a keyword: ${scopes}`);
      }
      const e = element.exec(line);
      if (e) {
        const at = line.indexOf(e[1]);
        if (!scopeAt(tokens, at).includes("storage.type.element.bg")) fail(where, `\`${e[1]}\` is not an element kind`);
      }
    });
  }

  // The snapshot: one line a token, `line:start-end text scopes`.
  const brune = fs.readFileSync(path.join(examples, "brune_biquadratic.bg"), "utf8");
  const rendered = scopesOf(brune)
    .out.flatMap(({ line, tokens }, n) =>
      tokens
        .filter((t) => line.slice(t.startIndex, t.endIndex).trim() !== "")
        .map((t) => `${n + 1}:${t.startIndex}-${t.endIndex} ${JSON.stringify(line.slice(t.startIndex, t.endIndex))} ${t.scopes.slice(1).join(" ") || "-"}`)
    )
    .join("\n") + "\n";
  if (process.env.UPDATE === "1" || !fs.existsSync(snapshotPath)) {
    fs.writeFileSync(snapshotPath, rendered);
    console.log(`wrote ${path.relative(root, snapshotPath)}`);
  } else if (fs.readFileSync(snapshotPath, "utf8") !== rendered) {
    fail(path.relative(root, snapshotPath), "the scopes differ from the snapshot (UPDATE=1 writes it anew)");
  }
  console.log(`${sources.length} sources, ${lines} lines tokenized, ${failures} failure(s)`);
  process.exit(failures === 0 ? 0 : 1);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
