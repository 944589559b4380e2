// The VS Code client of `culture lsp`: starts the server over stdio for .culture files and
// restarts it when the settings change. Highlighting is the TextMate grammar's (package.json).
"use strict";

const vscode = require("vscode");
const { LanguageClient, TransportKind } = require("vscode-languageclient/node");

let client;

function serverOptions() {
  const config = vscode.workspace.getConfiguration("culture");
  const command = config.get("path") || "culture";
  const args = [];
  for (const folder of config.get("importPaths") || []) {
    args.push("-I", folder);
  }
  args.push("lsp");
  return { command, args, transport: TransportKind.stdio };
}

async function start() {
  client = new LanguageClient(
    "culture",
    "Culture language server",
    serverOptions(),
    { documentSelector: [{ scheme: "file", language: "culture" }] }
  );
  try {
    await client.start();
  } catch (error) {
    vscode.window.showErrorMessage(
      `Could not start \`culture lsp\` (setting culture.path): ${error.message || error}`
    );
  }
}

async function activate(context) {
  await start();
  context.subscriptions.push(
    vscode.workspace.onDidChangeConfiguration(async (event) => {
      if (event.affectsConfiguration("culture.path") || event.affectsConfiguration("culture.importPaths")) {
        if (client) {
          await client.stop();
        }
        await start();
      }
    })
  );
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
