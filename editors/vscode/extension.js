// The cauer extension: highlighting comes from the TextMate grammar; everything else from the
// language server `cauer lsp` (stdio), started here with vscode-languageclient.
"use strict";
const vscode = require("vscode");
const { LanguageClient, TransportKind } = require("vscode-languageclient/node");

let client;

function activate(context) {
  const command = vscode.workspace.getConfiguration("cauer").get("path") || "cauer";
  const server = { command, args: ["lsp"], transport: TransportKind.stdio };
  client = new LanguageClient(
    "cauer",
    "cauer language server",
    { run: server, debug: server },
    { documentSelector: [{ scheme: "file", language: "bg" }] }
  );
  context.subscriptions.push({ dispose: () => client && client.stop() });
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
