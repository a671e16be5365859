//! `cauer lsp`: a Language Server Protocol server over stdio for `.bg` files.
//!
//! A thin layer over [`cauer::ide`]: it keeps the open documents (full-document sync), converts
//! positions (UTF-16 columns, the protocol's default) with [`cauer::ide::Lines`], and turns the
//! library's typed answers into protocol types. Diagnostics are published after every change.
//! The checks run on a worker thread, so the server keeps reading while one runs: a newer text
//! of a document cancels the check of an older one (asked between the check's phases, see
//! [`cauer::ide::Analysis::new_unless`]), and of the changes queued meanwhile only the newest is
//! checked, so a slow model never queues keystrokes. A request on a document whose check is
//! under way waits for it (its answer must be about the text the client has). A request that cannot be
//! answered gets an error response (an unknown method `MethodNotFound`, bad parameters
//! `InvalidParams`, a file `cauer fmt` refuses `RequestFailed`); a notification that cannot be
//! read is ignored; a client that disconnects ends the server.

use anyhow::Context;
use cauer::ide::{self, Analysis, CompletionKind, SymbolKind};
use cauer::lang::Span;
use lsp_server::{Connection, ErrorCode, Message, Notification, Request, Response};
use lsp_types as lsp;
use serde_json::Value;
use std::collections::HashMap;
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::{Arc, Mutex};

/// `cauer lsp`.
#[derive(clap::Args, Debug, Clone)]
pub struct LspArgs {
    /// Talk over stdin and stdout (the only transport; accepted because editors pass it).
    #[arg(long)]
    pub stdio: bool,
}

/// Where the diagnostic codes are explained (the table of `cauer explain`).
const EXPLAIN_URL: &str = "https://github.com/cauer-dev/cauer/blob/main/docs/language.md";

/// One open document.
struct Document {
    text: String,
    version: i32,
    /// The number of the newest text given to the worker (counted over every document).
    generation: u64,
    /// The analysis of `text`, `None` while its check is under way.
    analysis: Option<Analysis>,
    /// The requests that wait for the analysis of `text`.
    waiting: Vec<Request>,
}

/// What the main loop reacts to: a message of the client, or a check the worker finished.
enum Event {
    Client(Message),
    Checked {
        uri: String,
        generation: u64,
        analysis: Box<Analysis>,
    },
}

/// A text to check on the worker thread.
struct Job {
    uri: String,
    text: String,
    generation: u64,
}

/// The newest generation of each document, which the worker reads to cancel an outdated check.
type Latest = Arc<Mutex<HashMap<String, u64>>>;

struct Server {
    connection: Connection,
    documents: HashMap<String, Document>,
    /// The worker's queue of texts to check.
    jobs: Sender<Job>,
    latest: Latest,
    generation: u64,
    /// `shutdown` was received: only `exit` is expected.
    shut_down: bool,
}

/// Runs `cauer lsp` until the client sends `exit` or disconnects.
pub fn run(_args: &LspArgs) -> anyhow::Result<()> {
    let (connection, io_threads) = Connection::stdio();
    let capabilities = capabilities();
    let init = serde_json::json!({
        "capabilities": capabilities,
        "serverInfo": { "name": "cauer", "version": env!("CARGO_PKG_VERSION") },
    });
    match connection.initialize_start() {
        Ok((id, _params)) => {
            connection
                .initialize_finish(id, init)
                .context("the client did not finish the initialization")?;
        }
        // A client that disconnects before initializing ends the server quietly.
        Err(e) => {
            drop(connection);
            let _ = io_threads.join();
            return Err(anyhow::anyhow!("language server: {e}"));
        }
    }
    // The transport hands over one message at a time (a rendezvous channel); a thread moves
    // them into the unbounded queue of events, which the worker also writes its checks to.
    let (events, rx) = channel();
    let transport = connection.receiver.clone();
    let client_events = events.clone();
    std::thread::spawn(move || {
        while let Ok(msg) = transport.recv() {
            if client_events.send(Event::Client(msg)).is_err() {
                break;
            }
        }
    });
    let latest = Latest::default();
    let (jobs, queue) = channel();
    {
        let latest = latest.clone();
        std::thread::spawn(move || worker(queue, events, latest));
    }
    let mut server = Server {
        connection,
        documents: HashMap::new(),
        jobs,
        latest,
        generation: 0,
        shut_down: false,
    };
    let result = server.main_loop(rx);
    drop(server);
    let _ = io_threads.join();
    result
}

fn capabilities() -> lsp::ServerCapabilities {
    lsp::ServerCapabilities {
        text_document_sync: Some(lsp::TextDocumentSyncCapability::Kind(
            lsp::TextDocumentSyncKind::FULL,
        )),
        hover_provider: Some(lsp::HoverProviderCapability::Simple(true)),
        definition_provider: Some(lsp::OneOf::Left(true)),
        references_provider: Some(lsp::OneOf::Left(true)),
        document_symbol_provider: Some(lsp::OneOf::Left(true)),
        document_formatting_provider: Some(lsp::OneOf::Left(true)),
        code_action_provider: Some(lsp::CodeActionProviderCapability::Simple(true)),
        completion_provider: Some(lsp::CompletionOptions {
            trigger_characters: Some(vec![" ".into(), "(".into()]),
            ..Default::default()
        }),
        ..Default::default()
    }
}

/// Checks the texts of `queue` until the server drops its end: of the jobs queued, the newest
/// of each document, each abandoned as soon as a newer text of its document arrives.
fn worker(queue: Receiver<Job>, events: Sender<Event>, latest: Latest) {
    let mut pending: Vec<Job> = Vec::new();
    loop {
        if pending.is_empty() {
            match queue.recv() {
                Ok(job) => pending.push(job),
                Err(_) => return,
            }
        }
        while let Ok(job) = queue.try_recv() {
            pending.retain(|j| j.uri != job.uri);
            pending.push(job);
        }
        let job = pending.remove(0);
        let current = || {
            latest
                .lock()
                .map(|l| l.get(&job.uri) == Some(&job.generation))
                .unwrap_or(false)
        };
        if !current() {
            continue;
        }
        let analysis = Analysis::new_unless(&file_name(&job.uri), &job.text, &|| !current());
        if let Some(analysis) = analysis {
            let event = Event::Checked {
                uri: job.uri,
                generation: job.generation,
                analysis: Box::new(analysis),
            };
            if events.send(event).is_err() {
                return;
            }
        }
    }
}

/// The document a request is about (`params.textDocument.uri`, in every request answered here).
fn request_uri(req: &Request) -> Option<String> {
    req.params
        .get("textDocument")?
        .get("uri")?
        .as_str()
        .map(str::to_string)
}

impl Server {
    fn main_loop(&mut self, events: Receiver<Event>) -> anyhow::Result<()> {
        while let Ok(event) = events.recv() {
            match event {
                Event::Client(msg) => {
                    if self.handle(msg) {
                        return Ok(());
                    }
                }
                Event::Checked {
                    uri,
                    generation,
                    analysis,
                } => self.checked(uri, generation, *analysis),
            }
        }
        Ok(())
    }

    /// A check has ended: when its text is still the document's, its diagnostics are published
    /// and the requests that waited for it answered.
    fn checked(&mut self, uri: String, generation: u64, analysis: Analysis) {
        let Some(doc) = self.documents.get_mut(&uri) else {
            return;
        };
        if doc.generation != generation {
            return;
        }
        let published = diagnostics(&uri, &analysis);
        let version = doc.version;
        doc.analysis = Some(analysis);
        let waiting = std::mem::take(&mut doc.waiting);
        self.publish(&uri, published, Some(version));
        for req in waiting {
            let response = self.request(req);
            self.send(response.into());
        }
    }

    /// Handles one message; `true` when the server is to stop (`exit`).
    fn handle(&mut self, msg: Message) -> bool {
        match msg {
            Message::Request(req) if self.shut_down => {
                let response = Response::new_err(
                    req.id,
                    ErrorCode::InvalidRequest as i32,
                    "the server is shut down".into(),
                );
                self.send(response.into());
            }
            Message::Request(req) if req.method == "shutdown" => {
                self.shut_down = true;
                self.send(Response::new_ok(req.id, ()).into());
            }
            Message::Request(req) => {
                // A request on a document whose check is under way waits for it.
                if let Some(doc) = request_uri(&req).and_then(|u| self.documents.get_mut(&u)) {
                    if doc.analysis.is_none() {
                        doc.waiting.push(req);
                        return false;
                    }
                }
                let response = self.request(req);
                self.send(response.into());
            }
            Message::Notification(n) if n.method == "exit" => return true,
            Message::Notification(n) => self.notification(n),
            Message::Response(_) => {}
        }
        false
    }

    fn send(&self, msg: Message) {
        // A client that went away: the receiver ends the loop.
        let _ = self.connection.sender.send(msg);
    }

    fn notification(&mut self, n: Notification) {
        match n.method.as_str() {
            "textDocument/didOpen" => {
                if let Ok(p) = serde_json::from_value::<lsp::DidOpenTextDocumentParams>(n.params) {
                    let uri = p.text_document.uri.as_str().to_string();
                    self.set_text(uri, p.text_document.text, p.text_document.version);
                }
            }
            "textDocument/didChange" => {
                if let Ok(p) = serde_json::from_value::<lsp::DidChangeTextDocumentParams>(n.params)
                {
                    let uri = p.text_document.uri.as_str().to_string();
                    // Full sync: the last change holds the whole text.
                    if let Some(change) = p.content_changes.into_iter().last() {
                        if change.range.is_none() {
                            self.set_text(uri, change.text, p.text_document.version);
                        }
                    }
                }
            }
            "textDocument/didClose" => {
                if let Ok(p) = serde_json::from_value::<lsp::DidCloseTextDocumentParams>(n.params) {
                    let uri = p.text_document.uri.as_str().to_string();
                    if let Ok(mut latest) = self.latest.lock() {
                        latest.remove(&uri);
                    }
                    // The requests that waited for its check get empty answers.
                    if let Some(doc) = self.documents.remove(&uri) {
                        for req in doc.waiting {
                            let response = self.request(req);
                            self.send(response.into());
                        }
                    }
                    self.publish(&uri, Vec::new(), None);
                }
            }
            // `initialized`, `$/cancelRequest`, `didSave`, settings: nothing to do.
            _ => {}
        }
    }

    fn set_text(&mut self, uri: String, text: String, version: i32) {
        self.generation += 1;
        let generation = self.generation;
        if let Ok(mut latest) = self.latest.lock() {
            latest.insert(uri.clone(), generation);
        }
        let waiting = self
            .documents
            .remove(&uri)
            .map(|d| d.waiting)
            .unwrap_or_default();
        let job = Job {
            uri: uri.clone(),
            text: text.clone(),
            generation,
        };
        self.documents.insert(
            uri,
            Document {
                text,
                version,
                generation,
                analysis: None,
                waiting,
            },
        );
        // A worker that ended (it cannot, but for a panic) leaves the document unchecked.
        let _ = self.jobs.send(job);
    }

    /// The analysis of a document, made now if its check has not ended.
    fn analysis(&mut self, uri: &str) -> Option<&Analysis> {
        let doc = self.documents.get_mut(uri)?;
        if doc.analysis.is_none() {
            doc.analysis = Some(Analysis::new(&file_name(uri), &doc.text));
        }
        doc.analysis.as_ref()
    }

    fn publish(&self, uri: &str, diagnostics: Vec<lsp::Diagnostic>, version: Option<i32>) {
        let Ok(uri) = uri.parse::<lsp::Uri>() else {
            return;
        };
        let params = lsp::PublishDiagnosticsParams {
            uri,
            diagnostics,
            version,
        };
        self.send(Message::Notification(Notification::new(
            "textDocument/publishDiagnostics".into(),
            params,
        )));
    }

    fn request(&mut self, req: Request) -> Response {
        let id = req.id.clone();
        let result = match req.method.as_str() {
            "textDocument/hover" => self.with_position(req, |a, offset, _| {
                to_value(ide::hover(a, offset).map(|h| lsp::Hover {
                    contents: lsp::HoverContents::Markup(lsp::MarkupContent {
                        kind: lsp::MarkupKind::Markdown,
                        value: h.markdown,
                    }),
                    range: Some(range(a, h.span)),
                }))
            }),
            "textDocument/definition" => self.with_position(req, |a, offset, uri| {
                to_value(a.definition(offset).map(|span| location(a, uri, span)))
            }),
            "textDocument/completion" => self.with_position(req, |a, offset, _| {
                let items: Vec<lsp::CompletionItem> = ide::complete(a, offset)
                    .into_iter()
                    .map(completion)
                    .collect();
                to_value(items)
            }),
            "textDocument/references" => {
                match serde_json::from_value::<lsp::ReferenceParams>(req.params) {
                    Ok(p) => {
                        let uri = p.text_document_position.text_document.uri;
                        let include = p.context.include_declaration;
                        let position = p.text_document_position.position;
                        match self.analysis(uri.as_str()) {
                            Some(a) => {
                                let offset = offset(a, position);
                                let spans = a.references(offset, include);
                                let locations: Vec<lsp::Location> =
                                    spans.into_iter().map(|s| location(a, &uri, s)).collect();
                                Ok(to_value(locations))
                            }
                            None => Ok(Value::Null),
                        }
                    }
                    Err(e) => Err(invalid_params(e)),
                }
            }
            "textDocument/documentSymbol" => {
                self.with_document(req, |a, _| to_value(document_symbols(a)))
            }
            "textDocument/formatting" => {
                match serde_json::from_value::<lsp::DocumentFormattingParams>(req.params) {
                    Ok(p) => match self.analysis(p.text_document.uri.as_str()) {
                        Some(a) => formatting(a),
                        None => Ok(Value::Null),
                    },
                    Err(e) => Err(invalid_params(e)),
                }
            }
            "textDocument/codeAction" => {
                match serde_json::from_value::<lsp::CodeActionParams>(req.params) {
                    Ok(p) => {
                        let uri = p.text_document.uri;
                        match self.analysis(uri.as_str()) {
                            Some(a) => Ok(to_value(code_actions(a, &uri, p.range))),
                            None => Ok(Value::Null),
                        }
                    }
                    Err(e) => Err(invalid_params(e)),
                }
            }
            other => Err((
                ErrorCode::MethodNotFound,
                format!("cauer lsp does not answer `{other}`"),
            )),
        };
        match result {
            Ok(value) => Response::new_ok(id, value),
            Err((code, message)) => Response::new_err(id, code as i32, message),
        }
    }

    /// A request on a position of a document: `f(analysis, byte offset, uri)`.
    fn with_position(
        &mut self,
        req: Request,
        f: impl FnOnce(&Analysis, usize, &lsp::Uri) -> Value,
    ) -> Result<Value, (ErrorCode, String)> {
        let p = serde_json::from_value::<lsp::TextDocumentPositionParams>(req.params)
            .map_err(invalid_params)?;
        let uri = p.text_document.uri;
        Ok(match self.analysis(uri.as_str()) {
            Some(a) => f(a, offset(a, p.position), &uri),
            None => Value::Null,
        })
    }

    /// A request on a whole document: `f(analysis, uri)`.
    fn with_document(
        &mut self,
        req: Request,
        f: impl FnOnce(&Analysis, &lsp::Uri) -> Value,
    ) -> Result<Value, (ErrorCode, String)> {
        let p = serde_json::from_value::<lsp::DocumentSymbolParams>(req.params)
            .map_err(invalid_params)?;
        let uri = p.text_document.uri;
        Ok(match self.analysis(uri.as_str()) {
            Some(a) => f(a, &uri),
            None => Value::Null,
        })
    }
}

/// The last segment of a `file:` URI, the name in rendered messages.
fn file_name(uri: &str) -> String {
    uri.rsplit('/').next().unwrap_or(uri).to_string()
}

fn to_value(x: impl serde::Serialize) -> Value {
    serde_json::to_value(x).unwrap_or(Value::Null)
}

fn invalid_params(e: serde_json::Error) -> (ErrorCode, String) {
    (ErrorCode::InvalidParams, format!("invalid parameters: {e}"))
}

fn offset(a: &Analysis, p: lsp::Position) -> usize {
    a.lines.offset(
        &a.source,
        ide::Position {
            line: p.line,
            character: p.character,
        },
    )
}

fn range(a: &Analysis, span: Span) -> lsp::Range {
    let (start, end) = a.lines.range(&a.source, span);
    lsp::Range {
        start: lsp::Position::new(start.line, start.character),
        end: lsp::Position::new(end.line, end.character),
    }
}

fn location(a: &Analysis, uri: &lsp::Uri, span: Span) -> lsp::Location {
    lsp::Location {
        uri: uri.clone(),
        range: range(a, span),
    }
}

fn diagnostics(uri: &str, a: &Analysis) -> Vec<lsp::Diagnostic> {
    let parsed_uri = uri.parse::<lsp::Uri>().ok();
    let href = EXPLAIN_URL.parse::<lsp::Uri>().ok();
    a.diagnostics()
        .into_iter()
        .map(|d| lsp::Diagnostic {
            range: range(a, d.span),
            severity: Some(if d.error {
                lsp::DiagnosticSeverity::ERROR
            } else {
                lsp::DiagnosticSeverity::WARNING
            }),
            code: Some(lsp::NumberOrString::String(d.code.clone())),
            code_description: href.clone().map(|href| lsp::CodeDescription { href }),
            source: Some("cauer".into()),
            message: d.message,
            related_information: match &parsed_uri {
                Some(u) if !d.related.is_empty() => Some(
                    d.related
                        .into_iter()
                        .map(|(span, message)| lsp::DiagnosticRelatedInformation {
                            location: location(a, u, span),
                            message,
                        })
                        .collect(),
                ),
                _ => None,
            },
            tags: None,
            data: Some(serde_json::json!({
                "explain": format!("cauer explain {}", d.code),
                "fix": d.fix,
            })),
        })
        .collect()
}

fn completion(c: ide::Completion) -> lsp::CompletionItem {
    let kind = match c.kind {
        CompletionKind::Keyword => lsp::CompletionItemKind::KEYWORD,
        CompletionKind::Function => lsp::CompletionItemKind::FUNCTION,
        CompletionKind::Option => lsp::CompletionItemKind::ENUM_MEMBER,
        CompletionKind::Name(SymbolKind::Parameter) => lsp::CompletionItemKind::CONSTANT,
        CompletionKind::Name(SymbolKind::BondGraph | SymbolKind::Chain) => {
            lsp::CompletionItemKind::MODULE
        }
        CompletionKind::Name(_) => lsp::CompletionItemKind::VARIABLE,
    };
    lsp::CompletionItem {
        label: c.label,
        kind: Some(kind),
        detail: (!c.detail.is_empty()).then_some(c.detail),
        documentation: (!c.documentation.is_empty()).then_some(lsp::Documentation::MarkupContent(
            lsp::MarkupContent {
                kind: lsp::MarkupKind::Markdown,
                value: c.documentation,
            },
        )),
        ..Default::default()
    }
}

#[allow(deprecated)] // `DocumentSymbol::deprecated` must be written out.
fn document_symbols(a: &Analysis) -> Vec<lsp::DocumentSymbol> {
    fn convert(a: &Analysis, item: ide::OutlineItem) -> lsp::DocumentSymbol {
        let kind = match item.kind {
            Some(SymbolKind::Model) => lsp::SymbolKind::FILE,
            Some(SymbolKind::Parameter) => lsp::SymbolKind::CONSTANT,
            Some(SymbolKind::Plant) => lsp::SymbolKind::OBJECT,
            Some(SymbolKind::BondGraph | SymbolKind::Chain) => lsp::SymbolKind::MODULE,
            Some(SymbolKind::Junction) => lsp::SymbolKind::OPERATOR,
            Some(SymbolKind::Port) => lsp::SymbolKind::INTERFACE,
            Some(_) => lsp::SymbolKind::VARIABLE,
            None => lsp::SymbolKind::EVENT,
        };
        let full = range(a, item.span);
        let mut selection = range(a, item.name_span);
        // The selection must lie inside the full range.
        if selection.start < full.start || selection.end > full.end {
            selection = full;
        }
        lsp::DocumentSymbol {
            name: if item.name.is_empty() {
                "?".into()
            } else {
                item.name
            },
            detail: item.kind.map(|k| k.describe().to_string()),
            kind,
            tags: None,
            deprecated: None,
            range: full,
            selection_range: selection,
            children: Some(item.children.into_iter().map(|c| convert(a, c)).collect()),
        }
    }
    ide::outline(a).into_iter().map(|i| convert(a, i)).collect()
}

fn formatting(a: &Analysis) -> Result<Value, (ErrorCode, String)> {
    match a.format() {
        Ok(text) if text == a.source => Ok(to_value(Vec::<lsp::TextEdit>::new())),
        Ok(text) => {
            let end = a.lines.position(&a.source, a.source.len());
            Ok(to_value(vec![lsp::TextEdit {
                range: lsp::Range {
                    start: lsp::Position::new(0, 0),
                    end: lsp::Position::new(end.line, end.character),
                },
                new_text: text,
            }]))
        }
        Err(why) => Err((ErrorCode::RequestFailed, format!("cauer fmt: {why}"))),
    }
}

fn code_actions(a: &Analysis, uri: &lsp::Uri, within: lsp::Range) -> Vec<lsp::CodeActionOrCommand> {
    let from = offset(a, within.start);
    let to = offset(a, within.end);
    let mut actions = fix_actions(a, uri, from, to);
    // The sign hint of a `synthesize` step on the range: the relation to write instead.
    if let Some(fix) = ide::sign_fix(a, from, to) {
        actions.push(quickfix(
            uri,
            lsp::TextEdit {
                range: range(a, fix.span),
                new_text: fix.replacement.clone(),
            },
            format!("write `{}` (the response negated)", fix.replacement),
        ));
    }
    actions
}

/// The quick fixes of the diagnostics on `from..=to` ("did you mean" hints).
fn fix_actions(
    a: &Analysis,
    uri: &lsp::Uri,
    from: usize,
    to: usize,
) -> Vec<lsp::CodeActionOrCommand> {
    a.diagnostics()
        .into_iter()
        .filter(|d| d.span.start <= to && from <= d.span.end)
        .filter_map(|d| {
            let fix = d.fix.clone()?;
            let edit = lsp::TextEdit {
                range: range(a, d.span),
                new_text: fix.clone(),
            };
            Some(quickfix(
                uri,
                edit,
                format!("replace with `{fix}` ({})", d.code),
            ))
        })
        .collect()
}

/// A preferred quick fix that makes one edit in the document `uri`.
fn quickfix(uri: &lsp::Uri, edit: lsp::TextEdit, title: String) -> lsp::CodeActionOrCommand {
    // The protocol's own type: `Uri` caches its parse in a cell, never changed by hashing.
    #[allow(clippy::mutable_key_type)]
    let mut changes = HashMap::new();
    changes.insert(uri.clone(), vec![edit]);
    lsp::CodeActionOrCommand::CodeAction(lsp::CodeAction {
        title,
        kind: Some(lsp::CodeActionKind::QUICKFIX),
        edit: Some(lsp::WorkspaceEdit {
            changes: Some(changes),
            ..Default::default()
        }),
        is_preferred: Some(true),
        ..Default::default()
    })
}
